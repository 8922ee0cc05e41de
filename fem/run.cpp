#include "fem/run.hpp"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "fem/checkpoint.hpp"
#include "fem/scenes.hpp"
#include "run_support/atomic_file.hpp"
#include "run_support/stop_signal.hpp"

namespace ringfrag::fem {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* kHistoryHeader =
    "time_s,ring_mean_radius_m,ring_mean_radial_velocity_mps,ring_hoop_stress_mid_pa,"
    "ring_max_damage,failed_mass_fraction,kinetic_energy_j,internal_energy_j,total_energy_j,"
    "external_work_j,damping_work_j,bore_pressure_pa,bore_force_n,ring_outer_radius_m,length_m,max_"
    "radius_m";

std::string history_line(const RingMeasures& m) {
  std::ostringstream o;
  o.precision(9);
  o << m.time << ',' << m.mean_radius << ',' << m.mean_radial_velocity << ',' << m.hoop_stress_mid
    << ',' << m.max_damage << ',' << m.eroded_mass_fraction << ',' << m.kinetic_energy << ','
    << m.internal_energy << ',' << m.kinetic_energy + m.internal_energy << ',' << m.external_work
    << ',' << m.damping_work << ',' << m.bore_pressure << ',' << m.bore_force << ','
    << m.outer_radius << ',' << m.length << ',' << m.max_radius;
  return o.str();
}

/// Energy balance error: |E + W_damping - E0 - W_ext| over the largest of E0, W_ext and the kinetic
/// energy seen (the same normalisation as the SPH solver's, with the external work added).
struct EnergyCheck {
  double initial = 0, scale = 0, worst = 0;
  void start(const RingMeasures& m) {
    initial = m.kinetic_energy + m.internal_energy;
    scale = std::fabs(initial);
  }
  void add(const RingMeasures& m) {
    const double e = m.kinetic_energy + m.internal_energy;
    scale = std::max({scale, std::fabs(m.external_work), m.kinetic_energy});
    worst = std::max(worst, std::fabs(e + m.damping_work - initial - m.external_work));
  }
  double relative() const { return scale > 0 ? worst / scale : 0.0; }
};

void write_points(const fs::path& file, const ExplicitModel& model, MPI_Comm comm) {
  std::ostringstream rows;
  rows.precision(9);
  for (const PointSample& s : model.point_samples()) {
    rows << s.position[0] << ',' << s.position[1] << ',' << s.position[2] << ',' << s.hoop_stress
         << ',' << s.radial_stress << ',' << s.axial_stress << ',' << s.plastic_strain << ','
         << s.damage << '\n';
  }
  const std::vector<std::string> all = dealii::Utilities::MPI::gather(comm, rows.str(), 0);
  if (dealii::Utilities::MPI::this_mpi_process(comm) != 0) return;
  AtomicFile f(file);
  f.stream() << "x_m,y_m,z_m,hoop_stress_pa,radial_stress_pa,axial_stress_pa,plastic_strain,"
                "damage\n";
  for (const std::string& part : all) f.stream() << part;
  f.commit();
}

/// The mesh snapshots and the ParaView series file that lists them.
class MeshSeries {
 public:
  MeshSeries(fs::path dir, bool root) : dir_(std::move(dir)), root_(root) {
    if (root_) fs::create_directories(dir_);
  }
  void write(const ExplicitModel& model, MPI_Comm comm) {
    MPI_Barrier(comm);  // the directory exists before any rank writes into it
    const std::string name = model.write_mesh(dir_.string(), index_++);
    entries_.emplace_back(model.time(), name);
    if (!root_) return;
    std::ofstream pvd(dir_ / "mesh.pvd.tmp");
    dealii::DataOutBase::write_pvd_record(pvd, entries_);
    pvd.close();
    fs::rename(dir_ / "mesh.pvd.tmp", dir_ / "mesh.pvd");
  }
  /// The series so far (a checkpoint stores it).
  void transfer(Archive& a) {
    a.io(index_);
    a.io(entries_);
  }

 private:
  fs::path dir_;
  bool root_;
  unsigned index_ = 0;
  std::vector<std::pair<double, std::string>> entries_;
};

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

/// Shares of the wall time, rank 0's: the element loop without and with the library's
/// stress updates, the MPI exchanges, and the rest (nodal updates, diagnostics, output).
std::string profile_json(const StepProfile& p, double wall) {
  const double other = wall - p.elements - p.communication;
  std::ostringstream o;
  o.precision(4);
  o << "{\"material_update\": " << p.material_update / wall
    << ", \"element_kinematics_and_forces\": " << (p.elements - p.material_update) / wall
    << ", \"communication\": " << p.communication / wall
    << ", \"nodal_update_diagnostics_output\": " << other / wall << "}";
  return o.str();
}

}  // namespace

int run(const RunOptions& options, MPI_Comm comm) {
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  const unsigned ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  Parameters parameters = Parameters::from_file(options.case_file);
  for (const std::string& s : options.sets) parameters.set_assignment(s);
  Scene scene = build_scene(parameters, options.element_size, options.end_time);
  const bool write_point_file = parameters.get_bool("fem/write points", false);
  const double checkpoint_every = checkpoint_interval(parameters);
  // The effective parameters include the element size and end time the scene uses (from the
  // case file, its defaults or the command line).
  std::map<std::string, std::string> effective = parameters.entries();
  effective["(effective) element size"] = json_number(scene.element_size);
  effective["(effective) end time"] = json_number(scene.end_time);
  const CheckpointIdentity identity = checkpoint_identity("fem", effective, ranks);

  const fs::path dir = options.output_dir.empty()
                           ? fs::path("out") / fs::path(options.case_file).stem() / "fem"
                           : fs::path(options.output_dir);
  if (root) fs::create_directories(dir);
  const auto started = Clock::now();
  ExplicitModel model(comm, scene.mesh, *scene.material, scene.settings, scene.bore_pressure,
                      scene.initial_velocity);
  if (root) {
    std::cout << "ringfrag-fem: " << options.case_file << ", scene '" << scene.name << "', "
              << model.n_elements() << " hexahedra (h = " << scene.element_size * 1e3 << " mm), "
              << ranks << " rank(s), to " << scene.end_time * 1e6 << " us\n"
              << "  " << scene.material->describe() << "\n";
    for (const std::string& e : parameters.unread_entries())
      std::cout << "  ignored (not used by the FE model): " << e << "\n";
  }

  std::ostringstream history;
  MeshSeries meshes(dir / "mesh", root);
  EnergyCheck energy;
  RingMeasures m;
  double next_history = scene.history_interval, next_snapshot = scene.snapshot_interval;
  double next_progress = 0.1 * scene.end_time;
  double earlier_wall = 0;  // of the segments before the last restart [s]
  // The driver's state in a checkpoint (fem/checkpoint.hpp).
  auto driver_state = [&](Archive& a) {
    std::string text = history.str();
    a.io(text);
    if (a.is_loading()) {
      history.str("");
      history << text;
    }
    meshes.transfer(a);
    a.io(energy);
    a.io(m);
    for (double* x : {&next_history, &next_snapshot, &next_progress}) a.io(*x);
    a.io(earlier_wall);
  };
  const fs::path checkpoint_file = dir / "checkpoint.bin";
  auto write_checkpoint_now = [&]() {
    const auto now = Clock::now();
    const double segment = std::chrono::duration<double>(now - started).count();
    earlier_wall += segment;  // the checkpoint stores the wall time up to now
    save_checkpoint(checkpoint_file, identity, model, driver_state, comm);
    earlier_wall -= segment;
    if (root) {
      std::cout << "  checkpoint at t = " << json_number(model.time()) << " s, step "
                << model.steps() << ": " << checkpoint_file.string() << " ("
                << fs::file_size(checkpoint_file) << " bytes, "
                << std::chrono::duration<double>(Clock::now() - now).count() << " s)" << std::endl;
    }
  };
  const bool restart = !options.restart_file.empty();
  if (restart) {
    load_checkpoint(options.restart_file, identity, model, driver_state, comm);
  } else {
    history << kHistoryHeader << '\n';
    m = model.measure();
    energy.start(m);
    history << history_line(m) << '\n';
    meshes.write(model, comm);
  }
  const double start_time = model.time();  // a restart's checkpoint time
  double next_checkpoint = next_checkpoint_time(checkpoint_every, start_time);
  install_stop_handlers();
  int stopped_by = 0;  // the signal that stopped the run
  std::string failure;
  try {
    while (model.time() < scene.end_time * (1 - 1e-12)) {
      model.step();
      const bool last = model.time() >= scene.end_time * (1 - 1e-12);
      if (model.time() >= next_history || last) {
        m = model.measure();
        if (!std::isfinite(m.mean_radial_velocity) || !std::isfinite(m.kinetic_energy)) {
          throw std::runtime_error("fem: non-finite velocity at step " +
                                   std::to_string(model.steps()) +
                                   ", t = " + json_number(model.time()) + " s");
        }
        energy.add(m);
        history << history_line(m) << '\n';
        next_history += scene.history_interval;
      }
      if (model.time() >= next_snapshot || last) {
        meshes.write(model, comm);
        next_snapshot += scene.snapshot_interval;
      }
      if (root && (model.time() >= next_progress || last)) {
        const double wall = std::chrono::duration<double>(Clock::now() - started).count();
        const double fraction = model.time() / scene.end_time;
        const double done = (model.time() - start_time) / (scene.end_time - start_time);
        std::cout << "  t = " << std::setw(8) << model.time() * 1e6 << " us ("
                  << std::lround(100 * fraction) << " %), step " << model.steps()
                  << ", dt = " << model.time_step() << " s, ETA "
                  << std::lround(wall * (1 - done) / done) << " s" << std::endl;
        next_progress += 0.1 * scene.end_time;
      }
      // SIGTERM / SIGINT on any rank: every rank checkpoints at this step boundary and stops.
      stopped_by = dealii::Utilities::MPI::max(stop_signal(), comm);
      if (!last && stopped_by != 0) {
        write_checkpoint_now();
        break;
      }
      if (!last && model.time() >= next_checkpoint * (1 - 1e-12)) {
        write_checkpoint_now();
        next_checkpoint = next_checkpoint_time(checkpoint_every, model.time());
      }
    }
  } catch (const std::runtime_error& e) {
    failure = e.what();
    meshes.write(model, comm);  // the last state, for a look at what went wrong
  }
  const double wall = earlier_wall + std::chrono::duration<double>(Clock::now() - started).count();
  const int status = !failure.empty() ? 1 : stopped_by != 0 ? 128 + stopped_by : 0;
  const unsigned long eroded = model.n_eroded(), distorted = model.n_eroded_by_distortion();
  const double first_erosion = model.first_erosion_time();
  if (write_point_file) write_points(dir / "points.csv", model, comm);
  if (!root) return status;

  AtomicFile h(dir / "history.csv");
  h.stream() << history.str();
  h.commit();
  AtomicFile s(dir / "summary.json");
  const double element_steps = double(model.n_elements()) * model.steps();
  s.stream() << "{\n  \"scene\": \"" << scene.name << "\",\n"
             << "  \"element\": \"Q1 hexahedron, 2x2x2 Gauss points, mean dilatation\",\n"
             << "  \"n_elements\": " << model.n_elements() << ",\n"
             << "  \"element_size_m\": " << json_number(scene.element_size) << ",\n"
             << "  \"n_eroded\": " << eroded << ",\n"
             << "  \"n_eroded_by_distortion\": " << distorted << ",\n"
             << "  \"n_eroded_by_failure\": " << eroded - distorted << ",\n"
             << "  \"erosion_failed_points\": " << scene.settings.erosion_failed_points << ",\n"
             << "  \"first_erosion_time_s\": "
             << json_number(first_erosion < 0 ? NAN : first_erosion) << ",\n"
             << "  \"eroded_mass_fraction\": " << json_number(m.eroded_mass_fraction) << ",\n"
             << "  \"ring_mass_kg\": " << json_number(model.total_mass()) << ",\n"
             << "  \"final_time_s\": " << json_number(model.time()) << ",\n"
             << "  \"n_steps\": " << model.steps() << ",\n"
             << "  \"ranks\": " << ranks << ",\n"
             << "  \"wall_time_s\": " << json_number(wall) << ",\n"
             << "  \"element_steps_per_s\": " << json_number(element_steps / wall) << ",\n"
             << "  \"energy_error_rel\": " << json_number(energy.relative()) << ",\n"
             << "  \"hourglass_energy_fraction\": null,\n"
             << "  \"final_length_m\": " << json_number(m.length) << ",\n"
             << "  \"max_diameter_m\": " << json_number(2 * m.max_radius) << ",\n"
             << "  \"final_mean_radial_velocity_mps\": " << json_number(m.mean_radial_velocity)
             << ",\n"
             << "  \"profile\": " << profile_json(model.profile(), wall) << ",\n"
             << "  \"status\": \""
             << (status == 0   ? "completed"
                 : status == 1 ? "stopped"
                               : "interrupted")
             << "\""
             << checkpoint_summary_entries(options.restart_file,
                                           status > 1 ? checkpoint_file.string() : "")
             << "\n}\n";
  s.commit();
  std::cout << "  " << model.steps() << " steps, " << eroded << " of " << model.n_elements()
            << " elements eroded, energy error " << energy.relative() << ", " << wall << " s wall, "
            << element_steps / wall << " element-steps/s\n"
            << "  wrote " << dir.string() << "/{history.csv,summary.json,mesh/}" << std::endl;
  if (!failure.empty()) std::cerr << "ringfrag-fem: " << failure << '\n';
  if (status > 1)
    std::cout << "  interrupted by signal " << stopped_by << "; restart with --restart "
              << checkpoint_file.string() << std::endl;
  return status;
}

}  // namespace ringfrag::fem
