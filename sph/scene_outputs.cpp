#include "sph/scene_outputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <sstream>
#include <tuple>
#include <vector>

#include "run_support/ring_dimensions.hpp"
#include "run_support/tracers.hpp"
#include "sph/diagnostics.hpp"
#include "sph/parallel/rank_zero_file.hpp"

namespace ringfrag::sph {
namespace {

/// One recorded table (diagnostics.hpp): the integral over time of its values since the current
/// history interval began, and its file; `lines` writes one instant's rows.
class RecordedTable {
 public:
  using Lines = std::function<std::string(double time, const std::vector<double>& values)>;
  RecordedTable(const Ranks& ranks, const std::filesystem::path& path, std::string header,
                std::size_t n_values, Lines lines)
      : header_(std::move(header)),
        lines_(std::move(lines)),
        impulse_(n_values, 0.0),
        file_(ranks, path) {}
  /// A pressure table "time_s,COORDINATE,pressure_pa" at the given coordinate values.
  static RecordedTable pressure(const Ranks& ranks, const std::filesystem::path& path,
                                const std::string& name, std::vector<double> coordinate) {
    const std::size_t n = coordinate.size();
    return RecordedTable(ranks, path, pressure_table_header(name), n,
                         [coordinate](double t, const std::vector<double>& values) {
                           return pressure_table_lines(t, coordinate, values);
                         });
  }
  /// The header and the first row, at the start: 0 (nothing applied yet). (A restart restores
  /// the text written so far instead.)
  void start(double time) { file_.stream() << header_ << '\n' << lines_(time, impulse_); }
  void add(const std::vector<double>& values, double dt) {
    for (std::size_t k = 0; k < impulse_.size(); ++k) impulse_[k] += values[k] * dt;
  }
  /// The interval's mean, written at its middle; starts the next interval.
  void write_mean(double interval_start, double interval) {
    std::vector<double> mean(impulse_.size());
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] = impulse_[k] / interval;
    file_.stream() << lines_(interval_start + 0.5 * interval, mean);
    std::fill(impulse_.begin(), impulse_.end(), 0.0);
  }
  void commit() { file_.commit(); }
  void transfer(Archive& a) {
    a.io(impulse_);
    file_.transfer(a);
  }

 private:
  std::string header_;
  Lines lines_;
  std::vector<double> impulse_;  ///< per value [unit s]
  RankZeroFile file_;
};

/// ring_load.csv (shared_materials/ring_load_table.hpp): one row per cell of the initial section.
RecordedTable ring_load_table(const Ranks& ranks, const std::filesystem::path& path,
                              const SectionCells& cells) {
  return RecordedTable(ranks, path, "time_s,r0_m,z0_m,radial_m_s2,axial_m_s2", 2 * cells.count(),
                       [cells](double t, const std::vector<double>& values) {
                         std::ostringstream out;
                         out.precision(10);
                         for (int c = 0; c < cells.count(); ++c) {
                           out << t << ',' << cells.r_centre(c) << ',' << cells.z_centre(c) << ','
                               << values[2 * c] << ',' << values[2 * c + 1] << '\n';
                         }
                         return out.str();
                       });
}

std::vector<double> centres(int count, const std::function<double(int)>& centre) {
  std::vector<double> values(count);
  for (int k = 0; k < count; ++k) values[k] = centre(k);
  return values;
}

/// The products' load on the ring (diagnostics.hpp): bore_pressure.csv, p(t, z) on the bore,
/// end_pressure_lower.csv / end_pressure_upper.csv, p(t, r) on the end faces, and
/// ring_load.csv, the specific force per cell of the initial section, each as its
/// mean over every history interval written at the interval's middle, so that a table's
/// piecewise-linear replay carries the recorded impulse whatever the interval (instantaneous
/// samples every 0.25 us missed the spiky early load: the replayed ring ran 1-2 % ahead). The
/// bins are those of the initial ring (built before a restart's state).
class BorePressureOutput : public Output<3> {
 public:
  explicit BorePressureOutput(const OutputContext<3>& c)
      : dimensions_(read_ring_dimensions(c.parameters)),
        bins_(bore_bins(c.simulation.particles(), c.particle_spacing)),
        end_bins_(end_bins(bins_, dimensions_.inner_radius, dimensions_.outer_radius,
                           c.particle_spacing)),
        cells_(section_cells(dimensions_.inner_radius, dimensions_.outer_radius, dimensions_.height,
                             c.particle_spacing)),
        bore_(RecordedTable::pressure(
            c.ranks, c.directory / "bore_pressure.csv", "z_m",
            centres(bins_.count, [this](int k) { return bins_.centre(k); }))),
        lower_(RecordedTable::pressure(
            c.ranks, c.directory / "end_pressure_lower.csv", "r_m",
            centres(end_bins_.count, [this](int k) { return end_bins_.centre(k); }))),
        upper_(RecordedTable::pressure(
            c.ranks, c.directory / "end_pressure_upper.csv", "r_m",
            centres(end_bins_.count, [this](int k) { return end_bins_.centre(k); }))),
        ring_load_(ring_load_table(c.ranks, c.directory / "ring_load.csv", cells_)) {}

  void start(const Simulation<3>& sim) override {
    for (RecordedTable* t : {&bore_, &lower_, &upper_, &ring_load_}) t->start(sim.time());
    interval_start_ = last_time_ = sim.time();
  }
  void after_step(const Simulation<3>& sim) override {
    const std::vector<Vec<3>> force = sim.pair_forces(Role::explosive, Role::ring);
    const double dt = sim.time() - last_time_;
    const Particles<3>& p = sim.particles();
    bore_.add(bore_load_profile(p, force, bins_, dimensions_.inner_radius), dt);
    const std::array<std::vector<double>, 2> ends = end_load_profiles(p, force, end_bins_);
    lower_.add(ends[0], dt);
    upper_.add(ends[1], dt);
    ring_load_.add(ring_load_profile(p, force, cells_), dt);
    last_time_ = sim.time();
  }
  void at_history_time(const Simulation<3>& sim) override {
    const double interval = sim.time() - interval_start_;
    if (!(interval > 0)) return;
    for (RecordedTable* t : {&bore_, &lower_, &upper_, &ring_load_})
      t->write_mean(interval_start_, interval);
    interval_start_ = sim.time();
  }
  void finish(const Simulation<3>&, const FragmentList<3>&, RunStatus, JsonObject&) override {
    for (RecordedTable* t : {&bore_, &lower_, &upper_, &ring_load_}) t->commit();
  }
  void transfer(Archive& a) override {
    a.io(interval_start_);
    a.io(last_time_);
    for (RecordedTable* t : {&bore_, &lower_, &upper_, &ring_load_}) t->transfer(a);
  }

 private:
  ringfrag::RingDimensions dimensions_;
  BoreBins bins_;
  EndBins end_bins_;
  SectionCells cells_;
  RecordedTable bore_, lower_, upper_, ring_load_;
  double interval_start_ = 0, last_time_ = 0;  ///< [s]
};

/// tracers.csv (run_support/tracers.hpp): each tracer the mass-weighted filter of the ring
/// particles that started within 2 l of its target, fixed at the start (the scene as built, also
/// on a restart) and known to every rank, so a particle is found wherever it has migrated. Each
/// rank hands its members' states to rank 0, which averages them in (tracer, id) order.
class TracerOutput : public Output<3> {
 public:
  explicit TracerOutput(const OutputContext<3>& c)
      : targets_(tracer_targets(read_ring_dimensions(c.parameters))),
        file_(c.ranks, c.directory / "tracers.csv") {
    const double l = read_tracer_filter_length(c.parameters);
    const Particles<3>& p = c.simulation.particles();
    std::vector<Member> mine;
    for (std::size_t a = 0; a < p.n_real; ++a) {
      if (p.role[a] != Role::ring) continue;
      const Vec<3>& x = p.position[a];
      for (int t = 0; t < kTracers; ++t) {
        const double w = tracer_filter_weight(distance_to(targets_[t], x[0], x[1], x[2]), l);
        if (w > 0) mine.push_back({p.id[a], t, p.mass[a] * w});
      }
    }
    members_ = c.ranks.gather_records(mine, true);
    std::sort(members_.begin(), members_.end(), [](const Member& a, const Member& b) {
      return std::tie(a.id, a.tracer) < std::tie(b.id, b.tracer);
    });
  }

  void start(const Simulation<3>& sim) override {
    file_.stream() << tracer_header() << '\n';
    at_history_time(sim);
  }
  void at_history_time(const Simulation<3>& sim) override {
    const Particles<3>& p = sim.particles();
    std::vector<TracerRecord> records;
    for (std::size_t a = 0; a < p.n_real; ++a) {
      if (p.role[a] != Role::ring || !p.active[a]) continue;
      auto [first, last] =
          std::equal_range(members_.begin(), members_.end(), Member{p.id[a], 0, 0},
                           [](const Member& x, const Member& y) { return x.id < y.id; });
      if (first == last) continue;
      const std::array<double, TracerState::kFields> fields = state_of(sim, a).fields();
      for (auto m = first; m != last; ++m) records.push_back({m->tracer, m->id, m->weight, fields});
    }
    const std::array<TracerState, kTracers> states =
        average_tracer_records(Ranks::world().gather_records(records));
    for (int t = 0; t < kTracers; ++t)
      write_tracer_line(file_.stream(), sim.time(), targets_[t].name, states[t]);
  }
  void finish(const Simulation<3>&, const FragmentList<3>&, RunStatus, JsonObject&) override {
    file_.commit();
  }
  void transfer(Archive& a) override { file_.transfer(a); }

 private:
  struct Member {
    std::uint64_t id;     ///< global particle id
    std::int32_t tracer;  ///< index into targets_
    double weight;        ///< m W at the start [kg]
  };

  /// Particle a's own state, its stress on its own radial and hoop directions.
  static TracerState state_of(const Simulation<3>& sim, std::size_t a) {
    const Particles<3>& p = sim.particles();
    const Vec<3>& x = p.position[a];
    const double r = std::hypot(x[0], x[1]);
    const Vec<3> radial(x[0] / r, x[1] / r, 0), hoop(-x[1] / r, x[0] / r, 0);
    const MaterialState& h = p.history[a];
    return {r,
            x[2],
            hoop.dot(p.stress[a] * hoop),
            radial.dot(p.stress[a] * radial),
            p.stress[a](2, 2),
            h.plastic_strain,
            h.temperature,
            h.damage};
  }

  std::array<TracerTarget, kTracers> targets_;
  std::vector<Member> members_;  ///< every tracer's members, by id
  RankZeroFile file_;
};

/// The Taylor bar's final length (axial extent) and largest diameter over the active particles,
/// each plus one particle spacing (a particle stands for a cell of edge dx: the initial bar
/// measures exactly its nominal length and diameter this way).
class BarDimensionsOutput : public Output<3> {
 public:
  explicit BarDimensionsOutput(const OutputContext<3>& c) : dx_(c.particle_spacing) {}

  void finish(const Simulation<3>& sim, const FragmentList<3>&, RunStatus,
              JsonObject& summary) override {
    const Particles<3>& p = sim.particles();
    double extent[3] = {INFINITY, INFINITY, 0};  // z min, -z max, -r max: minima over the ranks
    for (std::size_t a = 0; a < p.n_real; ++a) {
      if (!p.active[a]) continue;
      extent[0] = std::min(extent[0], p.position[a][2]);
      extent[1] = std::min(extent[1], -p.position[a][2]);
      extent[2] = std::min(extent[2], -std::hypot(p.position[a][0], p.position[a][1]));
    }
    Ranks::world().min(extent, 3);
    const double z_min = extent[0], z_max = -extent[1], r_max = -extent[2];
    summary.number("final_length_m", z_max - z_min + dx_);
    summary.number("max_diameter_m", 2 * r_max + dx_);
  }

 private:
  double dx_;  ///< particle spacing [m]
};

/// profile.csv: the active particles, gathered from every rank and written by rank 0 in global
/// id order.
class ProfileOutput : public Output<1> {
 public:
  explicit ProfileOutput(const OutputContext<1>& c) : ranks_(c.ranks), directory_(c.directory) {}

  void finish(const Simulation<1>& sim, const FragmentList<1>&, RunStatus, JsonObject&) override {
    const std::vector<double> rows = gathered_rows(sim.particles());
    if (!ranks_.root()) return;
    std::vector<std::size_t> order(rows.size() / kColumns);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
      return rows[i * kColumns] < rows[j * kColumns];
    });
    AtomicFile f(directory_ / "profile.csv");
    f.stream() << "x_m,density_kgpm3,velocity_mps,pressure_pa,specific_energy_jpkg,"
                  "equivalent_plastic_strain,damage\n";
    for (std::size_t i : order) {
      for (int c = 1; c < kColumns; ++c)
        f.stream() << rows[i * kColumns + c] << (c + 1 < kColumns ? ',' : '\n');
    }
    f.commit();
  }

 private:
  static constexpr int kColumns = 8;  // id first, for the order

  /// Every rank's active particles as rows of kColumns (on rank 0; empty elsewhere).
  std::vector<double> gathered_rows(const Particles<1>& p) const {
    std::vector<double> rows;
    for (std::size_t a = 0; a < p.n_real; ++a) {
      if (!p.active[a]) continue;
      rows.insert(rows.end(), {static_cast<double>(p.id[a]), p.position[a][0], p.density[a],
                               p.velocity[a][0], p.pressure[a], p.specific_energy[a],
                               p.history[a].plastic_strain, p.history[a].damage});
    }
    return ranks_.gather_records(rows);
  }

  const Ranks& ranks_;
  std::filesystem::path directory_;
};

}  // namespace

void add_bore_pressure_output(OutputList<3>& outputs, const OutputContext<3>& context) {
  outputs.push_back(std::make_unique<BorePressureOutput>(context));
  add_tracer_output(outputs, context);
}

void add_tracer_output(OutputList<3>& outputs, const OutputContext<3>& context) {
  outputs.push_back(std::make_unique<TracerOutput>(context));
}

void add_bar_dimensions_output(OutputList<3>& outputs, const OutputContext<3>& context) {
  outputs.push_back(std::make_unique<BarDimensionsOutput>(context));
}

void add_profile_output(OutputList<1>& outputs, const OutputContext<1>& context) {
  outputs.push_back(std::make_unique<ProfileOutput>(context));
}

}  // namespace ringfrag::sph
