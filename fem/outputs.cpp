#include "fem/outputs.hpp"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "run_support/atomic_file.hpp"
#include "run_support/fragment_table.hpp"

namespace ringfrag::fem {
namespace {

namespace fs = std::filesystem;

/// Saves the text written so far, or restores it (a restart goes on appending to it).
void transfer_text(Archive& a, std::ostringstream& text) {
  std::string saved = text.str();
  a.io(saved);
  if (a.is_loading()) {
    text.str("");
    text << saved;
  }
}

std::string history_line(const RingMeasures& m) {
  std::ostringstream o;
  o.precision(9);
  write_ring_history(o, m.ring);
  o << ',' << m.external_work << ',' << m.damping_work << ',' << m.bore_pressure << ','
    << m.bore_force << ',' << m.outer_radius << ',' << m.length << ',' << m.max_radius;
  return o.str();
}

/// Energy balance error (fem/outputs.hpp).
struct EnergyCheck {
  double initial = 0, scale = 0, worst = 0;
  void start(const RingMeasures& m) {
    initial = m.ring.kinetic_energy + m.ring.internal_energy;
    scale = std::fabs(initial);
  }
  void add(const RingMeasures& m) {
    const double e = m.ring.kinetic_energy + m.ring.internal_energy;
    scale = std::max({scale, std::fabs(m.external_work), m.ring.kinetic_energy});
    worst = std::max(worst, std::fabs(e + m.damping_work - initial - m.external_work));
  }
  double relative() const { return scale > 0 ? worst / scale : 0.0; }
};

/// history.csv (written by rank 0 at the end), the energy check and the last measures.
class HistoryOutput : public Output {
 public:
  HistoryOutput(fs::path directory, bool root)
      : file_(std::move(directory) / "history.csv"), root_(root) {}

  void start(const ExplicitModel& model) override {
    text_ << ring_history_header()
          << ",external_work_j,damping_work_j,bore_pressure_pa,bore_force_n,ring_outer_radius_m,"
             "length_m,max_radius_m\n";
    last_ = model.measure();
    energy_.start(last_);
    text_ << history_line(last_) << '\n';
  }
  void at_history_time(const ExplicitModel& model) override {
    last_ = model.measure();
    if (!std::isfinite(last_.ring.mean_radial_velocity) ||
        !std::isfinite(last_.ring.kinetic_energy)) {
      std::ostringstream time;
      time.precision(10);
      time << model.time();
      throw std::runtime_error("fem: non-finite velocity at step " + std::to_string(model.steps()) +
                               ", t = " + time.str() + " s");
    }
    energy_.add(last_);
    text_ << history_line(last_) << '\n';
  }
  void finish(const ExplicitModel&, const NoSnapshotData&, RunStatus,
              JsonObject& summary) override {
    if (root_) {
      AtomicFile h(file_);
      h.stream() << text_.str();
      h.commit();
    }
    summary.number("energy_error_rel", energy_.relative());
    summary.number("eroded_mass_fraction", last_.ring.failed_mass_fraction);
    summary.number("final_length_m", last_.length);
    summary.number("max_diameter_m", 2 * last_.max_radius);
    summary.number("final_mean_radial_velocity_mps", last_.ring.mean_radial_velocity);
  }
  void transfer(Archive& a) override {
    transfer_text(a, text_);
    a.io(energy_);
    a.io(last_);
  }

 private:
  fs::path file_;
  bool root_;
  std::ostringstream text_;  ///< history.csv so far
  EnergyCheck energy_;
  RingMeasures last_;  ///< of the last history time
};

/// The mesh snapshots and the ParaView series file that lists them.
class MeshOutput : public Output {
 public:
  MeshOutput(fs::path dir, bool root, MPI_Comm comm)
      : dir_(std::move(dir)), root_(root), comm_(comm) {
    if (root_) create_output_directory(dir_);
  }
  void at_snapshot(const ExplicitModel& model, const NoSnapshotData&) override { write(model); }
  void finish(const ExplicitModel& model, const NoSnapshotData&, RunStatus status,
              JsonObject&) override {
    if (status == RunStatus::numerical_failure) write(model);  // a look at what went wrong
  }
  void transfer(Archive& a) override {
    a.io(index_);
    a.io(entries_);
  }

 private:
  void write(const ExplicitModel& model) {
    MPI_Barrier(comm_);  // the directory exists before any rank writes into it
    std::string name;
    try {
      errno = 0;
      name = model.write_mesh(dir_.string(), index_);
    } catch (const std::exception&) {  // deal.II's ExcIO says no more than "input/output error"
      const int error = errno;
      remove_partial_snapshot();
      errno = error;
      throw_output_error("write the mesh snapshot " + std::to_string(index_) + " into", dir_);
    }
    ++index_;
    entries_.emplace_back(model.time(), name);
    if (!root_) return;
    // mesh.pvd lists complete snapshots only: it is replaced after each one is written.
    std::ostringstream record;
    dealii::DataOutBase::write_pvd_record(record, entries_);
    AtomicFile pvd(dir_ / "mesh.pvd");
    pvd.stream() << record.str();
    pvd.commit();
  }

  /// Removes what a failed write of snapshot index_ left (mesh_NNNN.R.vtu, mesh_NNNN.pvtu):
  /// mesh.pvd lists the complete snapshots only, and no broken file stays beside them.
  void remove_partial_snapshot() const {
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "mesh_%04u.", index_);
    std::error_code ignored;
    for (const auto& entry : fs::directory_iterator(dir_, ignored)) {
      if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove(entry, ignored);
    }
  }

  fs::path dir_;
  bool root_;
  MPI_Comm comm_;
  unsigned index_ = 0;
  std::vector<std::pair<double, std::string>> entries_;
};

/// points.csv: every quadrature point at the end, gathered on rank 0.
class PointsOutput : public Output {
 public:
  PointsOutput(fs::path file, MPI_Comm comm) : file_(std::move(file)), comm_(comm) {}

  void finish(const ExplicitModel& model, const NoSnapshotData&, RunStatus, JsonObject&) override {
    std::ostringstream rows;
    rows.precision(9);
    for (const PointSample& s : model.point_samples()) {
      rows << s.position[0] << ',' << s.position[1] << ',' << s.position[2] << ',' << s.hoop_stress
           << ',' << s.radial_stress << ',' << s.axial_stress << ',' << s.plastic_strain << ','
           << s.damage << '\n';
    }
    const std::vector<std::string> all = dealii::Utilities::MPI::gather(comm_, rows.str(), 0);
    if (dealii::Utilities::MPI::this_mpi_process(comm_) != 0) return;
    AtomicFile f(file_);
    f.stream() << "x_m,y_m,z_m,hoop_stress_pa,radial_stress_pa,axial_stress_pa,plastic_strain,"
                  "damage\n";
    for (const std::string& part : all) f.stream() << part;
    f.commit();
  }

 private:
  fs::path file_;
  MPI_Comm comm_;
};

/// Every rank's `values` on rank 0, by rank (empty elsewhere). MPI_Gatherv of the raw bytes
/// of plain values: Utilities::MPI::gather serialises and compresses them (a second at 0.75 mm
/// on 2 ranks).
template <class T>
std::vector<std::vector<T>> gather_on_root(MPI_Comm comm, const std::vector<T>& values) {
  static_assert(std::is_trivially_copyable_v<T>);
  const unsigned ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  int bytes = static_cast<int>(values.size() * sizeof(T));
  std::vector<int> counts(root ? ranks : 0), offsets(root ? ranks : 0);
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (unsigned r = 0; r < counts.size(); ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<T> all(total / sizeof(T));
  MPI_Gatherv(values.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE,
              0, comm);
  std::vector<std::vector<T>> parts;
  for (unsigned r = 0; r < counts.size(); ++r) {
    const auto first = all.begin() + offsets[r] / sizeof(T);
    parts.emplace_back(first, first + counts[r] / sizeof(T));
  }
  return parts;
}

/// Every rank's element pieces on rank 0 (empty elsewhere), flattened to 15 doubles each (cell
/// numbers are far below 2^53: exact).
std::vector<ElementPiece> gather_pieces(const ExplicitModel& model, MPI_Comm comm) {
  constexpr int kWidth = 15;
  const std::vector<ElementPiece> pieces = model.element_pieces();
  std::vector<double> flat;
  flat.reserve(kWidth * pieces.size());
  for (const ElementPiece& p : pieces) {
    flat.push_back(static_cast<double>(p.cell));
    for (std::int64_t n : p.neighbours) flat.push_back(static_cast<double>(n));
    flat.insert(flat.end(), {p.mass, p.centre[0], p.centre[1], p.centre[2], p.velocity[0],
                             p.velocity[1], p.velocity[2], p.eroded ? 1.0 : 0.0});
  }
  std::vector<ElementPiece> all;
  for (const std::vector<double>& part : gather_on_root(comm, flat)) {
    for (std::size_t i = 0; i + kWidth <= part.size(); i += kWidth) {
      const double* v = &part[i];
      ElementPiece p;
      p.cell = static_cast<std::int64_t>(v[0]);
      for (int f = 0; f < 6; ++f) p.neighbours[f] = static_cast<std::int64_t>(v[1 + f]);
      p.mass = v[7];
      p.centre = Vector3(v[8], v[9], v[10]);
      p.velocity = Vector3(v[11], v[12], v[13]);
      p.eroded = v[14] != 0;
      all.push_back(p);
    }
  }
  return all;
}

/// fragment_count.csv at every snapshot and fragments.csv at the end (fem/fragments.hpp), in
/// the SPH's columns (n_particles: the fragment's elements), written by rank 0.
class FragmentOutput : public Output {
 public:
  FragmentOutput(fs::path directory, MPI_Comm comm)
      : directory_(std::move(directory)),
        comm_(comm),
        root_(dealii::Utilities::MPI::this_mpi_process(comm) == 0) {}

  void start(const ExplicitModel&) override { count_ << fragment_count_header(); }
  void at_snapshot(const ExplicitModel& model, const NoSnapshotData&) override {
    last_ = find_element_fragments(gather_pieces(model, comm_));
    count_.precision(9);
    count_ << model.time() << ',' << last_.fragments.size() << ',' << largest() << ','
           << last_.dust_mass << '\n';
  }
  void finish(const ExplicitModel& model, const NoSnapshotData&, RunStatus,
              JsonObject& summary) override {
    // Of the state the run ends in: after a numerical failure or a signal that is not the last
    // snapshot's, and last_ is not in the checkpoint.
    last_ = find_element_fragments(gather_pieces(model, comm_));
    summary.integer("n_fragments", static_cast<std::int64_t>(last_.fragments.size()));
    summary.number("largest_fragment_kg", largest());
    summary.number("dust_mass_kg", last_.dust_mass);
    if (!root_) return;
    AtomicFile count(directory_ / "fragment_count.csv");
    count.stream() << count_.str();
    count.commit();
    AtomicFile f(directory_ / "fragments.csv");
    f.stream().precision(9);
    f.stream() << fragments_header();
    for (std::size_t i = 0; i < last_.fragments.size(); ++i) {
      const ElementFragment& g = last_.fragments[i];
      write_fragment_row(f.stream(), i, g.mass, g.elements, g.centre, g.velocity);
    }
    f.commit();
  }
  void transfer(Archive& a) override { transfer_text(a, count_); }

 private:
  double largest() const { return last_.fragments.empty() ? 0.0 : last_.fragments[0].mass; }
  fs::path directory_;
  MPI_Comm comm_;
  bool root_;
  std::ostringstream count_;  ///< fragment_count.csv so far
  ElementFragmentList last_;
};

/// tracers.csv (run_support/tracers.hpp): each tracer the mass-weighted filter of the
/// quadrature points that started within 2 l of its target (the reference configuration, so a
/// restart finds the same members); every rank's members' states averaged and written by rank 0
/// at the end.
class TracerOutput : public Output {
 public:
  TracerOutput(fs::path file, MPI_Comm comm, bool root, const RingDimensions& ring,
               double filter_length)
      : file_(std::move(file)),
        comm_(comm),
        root_(root),
        targets_(tracer_targets(ring)),
        filter_length_(filter_length) {}

  void start(const ExplicitModel& model) override {
    text_ << tracer_header() << '\n';
    at_history_time(model);
  }
  void at_history_time(const ExplicitModel& model) override {
    if (!members_) members_ = model.tracer_members(targets_, filter_length_);
    std::vector<TracerRecord> all;
    for (const std::vector<TracerRecord>& part :
         gather_on_root(comm_, model.tracer_records(*members_)))
      all.insert(all.end(), part.begin(), part.end());
    if (!root_) return;
    const std::array<TracerState, kTracers> states = average_tracer_records(std::move(all));
    for (int t = 0; t < kTracers; ++t)
      write_tracer_line(text_, model.time(), targets_[t].name, states[t]);
  }
  void finish(const ExplicitModel&, const NoSnapshotData&, RunStatus, JsonObject&) override {
    if (!root_) return;
    AtomicFile f(file_);
    f.stream() << text_.str();
    f.commit();
  }
  void transfer(Archive& a) override { transfer_text(a, text_); }

 private:
  fs::path file_;
  MPI_Comm comm_;
  bool root_;
  std::array<TracerTarget, kTracers> targets_;
  double filter_length_;                                             ///< [m]
  std::optional<std::vector<ExplicitModel::TracerMember>> members_;  ///< this rank's
  std::ostringstream text_;
};

}  // namespace

OutputList fem_outputs(const fs::path& directory, bool write_points, MPI_Comm comm,
                       const std::optional<RingDimensions>& tracer_ring,
                       double tracer_filter_length) {
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  OutputList list;
  list.push_back(std::make_unique<HistoryOutput>(directory, root));
  list.push_back(std::make_unique<MeshOutput>(directory / "mesh", root, comm));
  list.push_back(std::make_unique<FragmentOutput>(directory, comm));
  if (write_points) list.push_back(std::make_unique<PointsOutput>(directory / "points.csv", comm));
  if (tracer_ring) {
    list.push_back(std::make_unique<TracerOutput>(directory / "tracers.csv", comm, root,
                                                  *tracer_ring, tracer_filter_length));
  }
  return list;
}

}  // namespace ringfrag::fem
