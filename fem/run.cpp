#include "fem/run.hpp"

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "fem/checkpoint.hpp"
#include "fem/outputs.hpp"
#include "fem/scenes.hpp"
#include "run_support/atomic_file.hpp"
#include "run_support/declared_entries.hpp"
#include "run_support/memory_budget.hpp"
#include "run_support/stop_signal.hpp"

namespace ringfrag::fem {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string json_number(double v) { return JsonObject::number_text(v, 10); }

/// Shares of the wall time, rank 0's: the element loop without and with the library's
/// stress updates, the MPI exchanges, and the rest (nodal updates, diagnostics, output).
JsonObject profile_json(const StepProfile& p, double wall) {
  const double other = wall - p.elements - p.communication;
  JsonObject o(4);
  o.number("material_update", p.material_update / wall);
  o.number("element_kinematics_and_forces", (p.elements - p.material_update) / wall);
  o.number("communication", p.communication / wall);
  o.number("nodal_update_diagnostics_output", other / wall);
  return o;
}

/// One run of an FE scene: set-up, time loop, finish (outputs: fem/outputs.hpp; checkpoint:
/// fem/checkpoint.hpp).
class FemRun {
 public:
  FemRun(const RunOptions& options, MPI_Comm comm);
  /// Runs to the end time (or a signal, or a numerical failure); returns the exit status.
  int execute();

 private:
  void describe(const Parameters& parameters) const;
  void start_outputs();
  /// Advances one step with the events it is due for; returns the signal that stops the run.
  int advance();
  void report_progress();
  void write_checkpoint();
  void transfer(Archive& a);
  int finish(RunStatus status, int signal, const std::string& failure);
  JsonObject summary(RunStatus status, double wall) const;

  const RunOptions& options_;
  MPI_Comm comm_;
  bool root_;
  unsigned ranks_;
  Scene scene_;
  CheckpointIdentity identity_;
  double checkpoint_every_ = 0;  ///< [s]
  fs::path dir_, checkpoint_file_;
  std::unique_ptr<ExplicitModel> model_;
  OutputList outputs_;
  Clock::time_point started_ = Clock::now();
  double start_time_ = 0;  ///< simulated time at the start (a restart's checkpoint) [s]
  // The driver's state in a checkpoint.
  double next_history_ = 0, next_snapshot_ = 0, next_progress_ = 0, next_checkpoint_ = 0;  ///< [s]
  double earlier_wall_ = 0;  ///< wall time of the segments before the last restart [s]
  /// This segment's time loop (from its first step to its last), for the stepping rate.
  Clock::time_point loop_started_ = Clock::now();
  double loop_wall_ = 0;  ///< [s]
  long loop_steps_ = 0;   ///< steps taken in it
};

Parameters read_case(const RunOptions& options) {
  Parameters parameters = Parameters::from_file(options.case_file);
  for (const std::string& s : options.sets) parameters.set_assignment(s);
  set_memory_budget(memory_budget(parameters));  // the mesh is refused if it cannot fit
  return parameters;
}

FemRun::FemRun(const RunOptions& options, MPI_Comm comm)
    : options_(options),
      comm_(comm),
      root_(dealii::Utilities::MPI::this_mpi_process(comm) == 0),
      ranks_(dealii::Utilities::MPI::n_mpi_processes(comm)) {
  const Parameters parameters = read_case(options);
  scene_ = build_scene(parameters);
  const bool write_points = parameters.get_bool("fem/write points", false);
  checkpoint_every_ = checkpoint_interval(parameters);
  refuse_undeclared_entries(parameters);  // a misspelt entry; a declared one unused here is noted
  // The effective parameters include the element size and end time the scene uses (from the
  // case file, its defaults or the command line).
  std::map<std::string, std::string> effective = parameters.entries();
  effective["(effective) element size"] = json_number(scene_.element_size);
  effective["(effective) end time"] = json_number(scene_.end_time);
  identity_ = checkpoint_identity("fem", effective, ranks_);
  dir_ = options.output_dir.empty() ? fs::path("out") / fs::path(options.case_file).stem() / "fem"
                                    : fs::path(options.output_dir);
  checkpoint_file_ = dir_ / "checkpoint.bin";
  if (root_) create_output_directory(dir_);
  started_ = Clock::now();
  model_ = std::make_unique<ExplicitModel>(comm, scene_.mesh, *scene_.material, scene_.settings,
                                           scene_.bore_pressure, scene_.initial_velocity);
  if (scene_.end_pressure) model_->set_end_pressure(scene_.end_pressure);
  if (scene_.recorded_load) model_->set_recorded_load(scene_.recorded_load);
  describe(parameters);
  outputs_ = fem_outputs(dir_, write_points, comm, scene_.tracer_ring, scene_.tracer_filter_length);
}

void FemRun::describe(const Parameters& parameters) const {
  if (!root_) return;
  std::cout << "ringfrag-fem: " << options_.case_file << ", scene '" << scene_.name << "', "
            << model_->n_elements() << " hexahedra (h = " << scene_.element_size * 1e3 << " mm), "
            << ranks_ << " rank(s), to " << scene_.end_time * 1e6 << " us\n"
            << "  " << scene_.material->describe() << "\n";
  for (const std::string& e : parameters.unread_entries())
    std::cout << "  ignored (not used by the FE model): " << e << "\n";
}

void FemRun::transfer(Archive& a) {
  for (auto& o : outputs_) o->transfer(a);
  for (double* x : {&next_history_, &next_snapshot_, &next_progress_}) a.io(*x);
  a.io(earlier_wall_);
}

void FemRun::start_outputs() {
  next_history_ = scene_.history_interval;
  next_snapshot_ = scene_.snapshot_interval;
  next_progress_ = 0.1 * scene_.end_time;
  if (!options_.restart_file.empty()) {
    load_checkpoint(
        options_.restart_file, identity_, *model_, [&](Archive& a) { transfer(a); }, comm_);
  } else {
    for (auto& o : outputs_) o->start(*model_);
    for (auto& o : outputs_) o->at_snapshot(*model_, {});
  }
  start_time_ = model_->time();
  next_checkpoint_ = next_checkpoint_time(checkpoint_every_, start_time_);
}

int FemRun::advance() {
  ExplicitModel& model = *model_;
  model.step();
  const bool last = model.time() >= scene_.end_time * (1 - 1e-12);
  if (model.time() >= next_history_ || last) {
    for (auto& o : outputs_) o->at_history_time(model);
    next_history_ += scene_.history_interval;
  }
  if (model.time() >= next_snapshot_ || last) {
    for (auto& o : outputs_) o->at_snapshot(model, {});
    next_snapshot_ += scene_.snapshot_interval;
  }
  if (root_ && (model.time() >= next_progress_ || last)) report_progress();
  // SIGTERM / SIGINT on any rank: every rank checkpoints at this step boundary and stops.
  const int signal = dealii::Utilities::MPI::max(stop_signal(), comm_);
  if (!last && signal != 0) {
    write_checkpoint();
    return signal;
  }
  if (!last && model.time() >= next_checkpoint_ * (1 - 1e-12)) {
    write_checkpoint();
    next_checkpoint_ = next_checkpoint_time(checkpoint_every_, model.time());
  }
  return 0;
}

void FemRun::report_progress() {
  const ExplicitModel& model = *model_;
  const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
  const double fraction = model.time() / scene_.end_time;
  const double done = (model.time() - start_time_) / (scene_.end_time - start_time_);
  std::cout << "  t = " << std::setw(8) << model.time() * 1e6 << " us ("
            << std::lround(100 * fraction) << " %), step " << model.steps()
            << ", dt = " << model.time_step() << " s, ETA " << std::lround(wall * (1 - done) / done)
            << " s" << std::endl;
  next_progress_ += 0.1 * scene_.end_time;
}

void FemRun::write_checkpoint() {
  const auto now = Clock::now();
  const double segment = std::chrono::duration<double>(now - started_).count();
  earlier_wall_ += segment;  // the checkpoint stores the wall time up to now
  save_checkpoint(
      checkpoint_file_, identity_, *model_, [&](Archive& a) { transfer(a); }, comm_);
  earlier_wall_ -= segment;
  if (!root_) return;
  std::cout << "  checkpoint at t = " << json_number(model_->time()) << " s, step "
            << model_->steps() << ": " << checkpoint_file_.string() << " ("
            << fs::file_size(checkpoint_file_) << " bytes, "
            << std::chrono::duration<double>(Clock::now() - now).count() << " s)" << std::endl;
}

int FemRun::execute() {
  start_outputs();
  install_stop_handlers();
  loop_started_ = Clock::now();
  const long steps_before = model_->steps();
  int signal = 0;
  const auto end_loop = [&]() {
    loop_wall_ = std::chrono::duration<double>(Clock::now() - loop_started_).count();
    loop_steps_ = model_->steps() - steps_before;
  };
  try {
    while (signal == 0 && model_->time() < scene_.end_time * (1 - 1e-12)) signal = advance();
  } catch (const OutputError&) {
    throw;  // not a numerical failure: main() reports it with its own exit status
  } catch (const std::runtime_error& e) {
    end_loop();
    return finish(RunStatus::numerical_failure, 0, e.what());
  }
  end_loop();
  return finish(signal != 0 ? RunStatus::interrupted : RunStatus::completed, signal, "");
}

/// The run's own summary.json entries: the mesh, the erosion, the time and the speed.
JsonObject FemRun::summary(RunStatus status, double wall) const {
  const ExplicitModel& model = *model_;
  const unsigned long eroded = model.n_eroded(), distorted = model.n_eroded_by_distortion();
  const double first_erosion = model.first_erosion_time();
  const double element_steps = double(model.n_elements()) * model.steps();
  JsonObject s(10);
  s.text("scene", scene_.name)
      .text("element", scene_.settings.one_point
                           ? "Q1 hexahedron, one point (uniform strain), viscous hourglass control"
                           : "Q1 hexahedron, 2x2x2 Gauss points, mean dilatation");
  s.integer("n_elements", model.n_elements()).number("element_size_m", scene_.element_size);
  s.integer("n_eroded", eroded).integer("n_eroded_by_distortion", distorted);
  s.integer("n_eroded_by_failure", eroded - distorted);
  s.integer("erosion_failed_points", scene_.settings.erosion_failed_points);
  s.number("first_erosion_time_s", first_erosion < 0 ? NAN : first_erosion);
  s.number("ring_mass_kg", model.total_mass()).number("final_time_s", model.time());
  s.integer("n_steps", model.steps()).integer("ranks", ranks_).number("wall_time_s", wall);
  s.number("element_steps_per_s", element_steps / wall);
  // The time loop alone (this segment's steps over its wall time, with the diagnostics and
  // snapshots taken in it): without the setup before it and the final outputs after it.
  const double setup = std::chrono::duration<double>(loop_started_ - started_).count();
  s.number("setup_wall_time_s", setup);
  s.number("stepping_element_steps_per_s",
           loop_wall_ > 0 ? double(model.n_elements()) * loop_steps_ / loop_wall_ : NAN);
  const double hourglass = model.hourglass_work();
  if (scene_.settings.one_point) {  // LS-DYNA's guide: below 0.1 of the internal energy
    s.number("hourglass_work_j", hourglass);
    s.number("hourglass_energy_fraction", hourglass / model.measure().ring.internal_energy);
  } else {
    s.null("hourglass_energy_fraction");
  }
  s.object("profile", profile_json(model.profile(), wall));
  s.text("status", status == RunStatus::numerical_failure ? "stopped" : status_name(status));
  return s;
}

int FemRun::finish(RunStatus status, int signal, const std::string& failure) {
  JsonObject entries(10);
  for (auto& o : outputs_) o->finish(*model_, {}, status, entries);
  const double wall =
      earlier_wall_ + std::chrono::duration<double>(Clock::now() - started_).count();
  const int code = status == RunStatus::numerical_failure ? 1
                   : status == RunStatus::interrupted     ? 128 + signal
                                                          : 0;
  JsonObject all = summary(status, wall);  // collective: the erosion counts are all ranks'
  if (!root_) return code;
  for (const auto& [key, value] : entries.entries()) all.raw(key, value);
  add_checkpoint_entries(all, options_.restart_file,
                         status == RunStatus::interrupted ? checkpoint_file_.string() : "");
  AtomicFile s(dir_ / "summary.json");
  s.stream() << all.document();
  s.commit();
  const double element_steps = double(model_->n_elements()) * model_->steps();
  std::cout << "  " << model_->steps() << " steps, " << all.value("n_eroded") << " of "
            << model_->n_elements() << " elements eroded, energy error "
            << entries.value("energy_error_rel") << ", " << wall << " s wall, "
            << element_steps / wall << " element-steps/s\n"
            << "  wrote " << dir_.string() << "/{history.csv,summary.json,mesh/}" << std::endl;
  if (!failure.empty()) std::cerr << "ringfrag-fem: " << failure << '\n';
  if (status == RunStatus::interrupted)
    std::cout << "  interrupted by signal " << signal << "; restart with --restart "
              << checkpoint_file_.string() << std::endl;
  return code;
}

}  // namespace

int run(const RunOptions& options, MPI_Comm comm) {
  FemRun run(options, comm);
  return run.execute();
}

}  // namespace ringfrag::fem
