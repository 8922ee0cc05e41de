#include "sph/outputs.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "run_support/fragment_table.hpp"
#include "sph/diagnostics.hpp"
#include "sph/output/snapshot_writer.hpp"
#include "sph/parallel/distributed_fragments.hpp"
#include "sph/parallel/rank_zero_file.hpp"

namespace ringfrag::sph {
namespace {

namespace fs = std::filesystem;

/// history.csv and the energy error it shows.
template <int dim>
class HistoryOutput : public Output<dim> {
 public:
  explicit HistoryOutput(const OutputContext<dim>& c)
      : file_(c.ranks, c.directory / "history.csv") {}

  void start(const Simulation<dim>& sim) override {
    first_ = measure(sim);
    file_.stream() << history_header() << '\n' << history_line(first_) << '\n';
    reference_energy_ = std::max(std::fabs(first_.ring.total_energy), first_.ring.kinetic_energy);
  }
  void at_history_time(const Simulation<dim>& sim) override {
    const HistoryRow row = measure(sim);
    file_.stream() << history_line(row) << '\n';
    track_energy(row);
  }
  void finish(const Simulation<dim>& sim, const FragmentList<dim>&, RunStatus status,
              JsonObject& summary) override {
    const HistoryRow last = measure(sim);
    if (status != RunStatus::numerical_failure && last.ring.time > first_.ring.time) {
      track_energy(last);
    }
    file_.commit();
    summary.number("energy_error_rel",
                   reference_energy_ > 0 ? max_energy_drift_ / reference_energy_ : 0);
    summary.number("final_max_pressure_pa", last.max_pressure);
  }
  void transfer(Archive& a) override {
    a.io(first_);
    a.io(max_energy_drift_);
    a.io(reference_energy_);
    file_.transfer(a);
  }

 private:
  void track_energy(const HistoryRow& row) {
    reference_energy_ = std::max(reference_energy_, row.ring.kinetic_energy);
    max_energy_drift_ =
        std::max(max_energy_drift_, std::fabs(row.ring.total_energy - first_.ring.total_energy));
  }

  RankZeroFile file_;
  HistoryRow first_;                                    ///< the row at t = 0
  double max_energy_drift_ = 0, reference_energy_ = 0;  ///< [J]
};

/// The first time a ring particle failed (over all ranks).
template <int dim>
class FirstFailureOutput : public Output<dim> {
 public:
  explicit FirstFailureOutput(const OutputContext<dim>& c) : ranks_(c.ranks) {}

  void after_step(const Simulation<dim>& sim) override {
    if (first_failure_ >= 0) return;  // this rank's; the run's is the earliest over the ranks
    const Particles<dim>& p = sim.particles();
    for (std::size_t a = 0; a < p.n_real; ++a) {
      if (p.role[a] == Role::ring && p.history[a].failed) {
        first_failure_ = sim.time();
        return;
      }
    }
  }
  void finish(const Simulation<dim>&, const FragmentList<dim>&, RunStatus,
              JsonObject& summary) override {
    double first = first_failure_;
    if (ranks_.distributed()) {  // a failed particle stays failed (and may have migrated since)
      first = ranks_.min(first < 0 ? INFINITY : first);
      if (!std::isfinite(first)) first = -1;
    }
    if (first < 0) {
      summary.null("first_failure_time_s");
    } else {
      summary.number("first_failure_time_s", first);
    }
  }
  void transfer(Archive& a) override { a.io(first_failure_); }

 private:
  const Ranks& ranks_;
  double first_failure_ = -1;  ///< [s]; -1 before the first failure
};

/// fragment_count.csv at every snapshot, fragments.csv at the end.
template <int dim>
class FragmentOutput : public Output<dim> {
 public:
  explicit FragmentOutput(const OutputContext<dim>& c)
      : ranks_(c.ranks),
        directory_(c.directory),
        count_(c.ranks, c.directory / "fragment_count.csv") {}

  void start(const Simulation<dim>&) override { count_.stream() << fragment_count_header(); }
  void at_snapshot(const Simulation<dim>& sim, const FragmentList<dim>& f) override {
    count_.stream() << sim.time() << ',' << f.fragments.size() << ',' << largest(f) << ','
                    << f.dust_mass << '\n';
  }
  void finish(const Simulation<dim>&, const FragmentList<dim>& f, RunStatus,
              JsonObject& summary) override {
    count_.commit();
    if (ranks_.root()) write_fragments(f);
    summary.integer("n_fragments", static_cast<std::int64_t>(f.fragments.size()));
    summary.number("largest_fragment_kg", largest(f));
    summary.number("ring_mass_kg", f.ring_mass);
    summary.number("dust_mass_kg", f.dust_mass);
  }
  void transfer(Archive& a) override { count_.transfer(a); }

 private:
  static double largest(const FragmentList<dim>& f) {
    return f.fragments.empty() ? 0.0 : f.fragments[0].mass;
  }
  void write_fragments(const FragmentList<dim>& list) const {
    AtomicFile f(directory_ / "fragments.csv");
    f.stream() << fragments_header();
    for (std::size_t i = 0; i < list.fragments.size(); ++i) {
      const Fragment<dim>& g = list.fragments[i];
      write_fragment_row(f.stream(), i, g.mass, g.particles, in_space(g.centre),
                         in_space(g.velocity));
    }
    f.commit();
  }

  const Ranks& ranks_;
  fs::path directory_;
  RankZeroFile count_;
};

/// failures.csv at the end: every FailureRecord of the run, gathered from the ranks and sorted
/// by global id (the same file on any rank or thread count). Position in cylindrical
/// coordinates about the z axis (the rings' axis), the last intact stress in its components.
template <int dim>
class FailureOutput : public Output<dim> {
 public:
  explicit FailureOutput(const OutputContext<dim>& c)
      : ranks_(c.ranks), path_(c.directory / "failures.csv") {}

  void finish(const Simulation<dim>& sim, const FragmentList<dim>&, RunStatus,
              JsonObject& summary) override {
    const std::vector<FailureRecord> records = gathered(sim.failures());
    summary.integer("n_failures", static_cast<std::int64_t>(records.size()));
    summary.integer("n_torn", std::count_if(records.begin(), records.end(),
                                            [](const FailureRecord& r) { return r.torn != 0; }));
    if (!ranks_.root()) return;
    AtomicFile f(path_);
    f.stream()
        << std::setprecision(10)
        << "id,role,material,model,time_s,r_m,theta_rad,z_m,r0_m,theta0_rad,z0_m,"
           "triaxiality,equivalent_stress_pa,pressure_pa,plastic_strain,"
           "plastic_strain_rate_per_s,temperature_k,density_kgpm3,specific_energy_jpkg,sigma_rr_pa,"
           "sigma_tt_pa,sigma_zz_pa,sigma_rz_pa,product_neighbours,neighbours\n";
    for (const FailureRecord& r : records) write_line(f.stream(), sim, r);
    f.commit();
  }

 private:
  /// Every rank's records on rank 0, sorted by id (empty elsewhere).
  std::vector<FailureRecord> gathered(const std::vector<FailureRecord>& local) const {
    std::vector<FailureRecord> all = ranks_.gather_records(local);
    std::sort(all.begin(), all.end(),
              [](const FailureRecord& x, const FailureRecord& y) { return x.id < y.id; });
    return all;
  }
  static void write_line(std::ostream& out, const Simulation<dim>& sim, const FailureRecord& r) {
    static const char* const roles[] = {"ring", "explosive", "other"};
    const DamageModel* damage = sim.materials()[r.material]->damage();
    const double theta = std::atan2(r.position[1], r.position[0]);
    const double c = std::cos(theta), s = std::sin(theta);
    const auto& t = r.last_stress;  // xx, yy, zz, xy, xz, yz
    const double rr = c * c * t[0] + s * s * t[1] + 2 * c * s * t[3];
    const double tt = s * s * t[0] + c * c * t[1] - 2 * c * s * t[3];
    const double rz = c * t[4] + s * t[5];
    out << r.id << ',' << roles[static_cast<int>(r.role)] << ','
        << sim.materials()[r.material]->name() << ','
        << (r.torn   ? "torn"
            : damage ? damage->name()
                     : "none")
        << ',' << r.time << ',' << std::hypot(r.position[0], r.position[1]) << ',' << theta << ','
        << r.position[2] << ',' << std::hypot(r.initial_position[0], r.initial_position[1]) << ','
        << std::atan2(r.initial_position[1], r.initial_position[0]) << ',' << r.initial_position[2]
        << ',' << r.triaxiality << ',' << r.equivalent_stress << ',' << r.pressure << ','
        << r.plastic_strain << ',' << r.plastic_strain_rate << ',' << r.temperature << ','
        << r.density << ',' << r.specific_energy << ',' << rr << ',' << tt << ',' << t[2] << ','
        << rz << ',' << r.product_neighbours << ',' << r.neighbours << '\n';
  }

  const Ranks& ranks_;
  fs::path path_;
};

/// Every particle at every snapshot time (positions padded to 3D), with its fragment.
template <int dim>
class SnapshotOutput : public Output<dim> {
 public:
  explicit SnapshotOutput(const OutputContext<dim>& c)
      : writer_((c.directory / "snapshots").string(), "snapshot", c.ranks.distributed()) {}

  void at_snapshot(const Simulation<dim>& sim, const FragmentList<dim>& f) override;
  void transfer(Archive& a) override { writer_.transfer(a); }

 private:
  SnapshotWriter writer_;
};

template <int dim>
void SnapshotOutput<dim>::at_snapshot(const Simulation<dim>& sim, const FragmentList<dim>& f) {
  const Particles<dim>& p = sim.particles();
  const std::size_t n = p.n_real;
  std::vector<double> x(3 * n, 0.0), v(3 * n, 0.0), stress(9 * n), eps(n), damage(n), temp(n);
  std::vector<int> material(n), fragment(n, -1), active(n), id(n);
  for (std::size_t a = 0; a < n; ++a) {
    for (int d = 0; d < dim; ++d) {
      x[3 * a + d] = p.position[a][d];
      v[3 * a + d] = p.velocity[a][d];
    }
    for (int k = 0; k < 9; ++k) stress[9 * a + k] = p.stress[a](k / 3, k % 3);
    eps[a] = p.history[a].plastic_strain;
    damage[a] = p.history[a].damage;
    temp[a] = p.history[a].temperature;
    material[a] = p.material[a];
    id[a] = static_cast<int>(p.id[a]);
    active[a] = p.active[a];
    if (a < f.fragment_of.size()) fragment[a] = f.fragment_of[a];
  }
  writer_.write(sim.time(), sim.steps(), n, x.data(),
                {{"velocity", 3, v.data()},
                 {"density", 1, p.density.data()},
                 {"pressure", 1, p.pressure.data()},
                 {"specific_energy", 1, p.specific_energy.data()},
                 {"stress", 9, stress.data()},
                 {"plastic_strain", 1, eps.data()},
                 {"damage", 1, damage.data()},
                 {"temperature", 1, temp.data()}},
                {{"material", material.data()},
                 {"fragment_id", fragment.data()},
                 {"active", active.data()},
                 {"id", id.data()}});
}

}  // namespace

template <int dim>
OutputList<dim> common_outputs(const OutputContext<dim>& context) {
  OutputList<dim> list;
  list.push_back(std::make_unique<HistoryOutput<dim>>(context));
  list.push_back(std::make_unique<FirstFailureOutput<dim>>(context));
  list.push_back(std::make_unique<FragmentOutput<dim>>(context));
  list.push_back(std::make_unique<FailureOutput<dim>>(context));
  list.push_back(std::make_unique<SnapshotOutput<dim>>(context));
  return list;
}

template OutputList<1> common_outputs<1>(const OutputContext<1>&);
template OutputList<2> common_outputs<2>(const OutputContext<2>&);
template OutputList<3> common_outputs<3>(const OutputContext<3>&);

}  // namespace ringfrag::sph
