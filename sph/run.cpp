#include "sph/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "run_support/child_process.hpp"
#include "run_support/declared_entries.hpp"
#include "run_support/memory_budget.hpp"
#include "run_support/stop_signal.hpp"
#include "sph/checkpoint.hpp"
#include "sph/output/snapshot_writer.hpp"
#include "sph/outputs.hpp"
#include "sph/parallel/distributed_fragments.hpp"
#include "sph/parallel/domain_decomposition.hpp"
#include "sph/parallel/rank_zero_file.hpp"
#include "sph/scene_registry.hpp"

namespace ringfrag::sph {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kVersion = "ringfrag 0.1.0";

int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// Peak resident memory of this process [bytes] (Linux /proc/self/status VmHWM), 0 if unknown.
double peak_memory_bytes() { return proc_memory_entry("/proc/self/status", "VmHWM:"); }

/// A progress line on rank 0 at most every 5 s of wall time.
struct Progress {
  Clock::time_point start = Clock::now(), last = Clock::now();
  double start_time = 0;  ///< simulated time at the start (a restart's checkpoint) [s]
  void report(double t, double end, long step, double dt, std::size_t n, std::uint64_t limiting,
              bool force) {
    if (!Ranks::world().root()) return;
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last).count();
    if (!force && since < 5.0) return;
    last = now;
    const double wall = seconds();
    const double eta = t > start_time ? wall * (end - t) / (t - start_time) : 0;
    std::cerr << std::setprecision(4) << "ringfrag-sph: t = " << t * 1e6 << " us / " << end * 1e6
              << " us, step " << step << ", dt = " << dt * 1e9 << " ns (particle id " << limiting
              << "), " << n << " particles, wall " << wall << " s, ETA " << eta << " s\n";
  }
  /// Wall time since the start of this process's segment [s].
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
};

/// The scene, or on a distributed run this rank's share of it. A builder that honours its
/// ParticleFilter is run twice: once to offer every rank's sample of the sites (global id mod
/// rank count) to the first partition, once to build the particles of the own region only;
/// another builds the whole scene, which is then cut (docs/sph.md, "Distributed runs").
template <int dim>
Scene<dim> build_own_share(const Parameters& parameters, DomainDecomposition<dim>* decomposition) {
  if (!decomposition) return build_scene<dim>(parameters);
  const Ranks& ranks = decomposition->ranks();
  const auto size = static_cast<std::uint64_t>(ranks.size());
  const auto rank = static_cast<std::uint64_t>(ranks.rank());
  std::vector<double> sample;
  std::vector<std::uint64_t> ids;
  Scene<dim> scene = build_scene<dim>(parameters, [&](const Vec<dim>& x, std::uint64_t id) {
    if (id % size == rank) {
      sample.insert(sample.end(), x.data(), x.data() + dim);
      ids.push_back(id);
    }
    return false;
  });
  if (!scene.filtered) {
    decomposition->keep_own_share(scene.particles);
    return scene;
  }
  decomposition->partition_first(sample, ids);
  sample = {};
  ids = {};
  return build_scene<dim>(parameters,
                          [&](const Vec<dim>& x, std::uint64_t) { return decomposition->owns(x); });
}

/// The simulation of a built scene (on a distributed run, of this rank's share).
template <int dim>
std::unique_ptr<Simulation<dim>> make_simulation(Scene<dim>& scene,
                                                 DomainDecomposition<dim>* decomposition) {
  auto sim = std::make_unique<Simulation<dim>>(
      std::move(scene.particles), std::move(scene.materials), std::move(scene.numerics),
      std::move(scene.boundaries), scene.settings);
  sim->distribute(decomposition);
  sim->initialise();
  return sim;
}

/// One run of a scene: set-up, time loop, finish (the outputs are sph/outputs.hpp's and the
/// scene's own; the checkpoint is sph/checkpoint.hpp's).
template <int dim>
class SphRun {
 public:
  SphRun(const Parameters& parameters, const RunOptions& options, const fs::path& dir);
  /// Runs to the end time (or a signal, or a numerical failure); returns the exit status.
  int execute();

 private:
  void read_schedule(const Parameters& parameters);
  void start_outputs();
  /// Advances one step with the events it is due for; returns the signal that stops the run.
  int advance();
  void write_checkpoint();
  void transfer(Archive& a);
  void finish(RunStatus status);
  JsonObject summary();
  void add_wait_shares(JsonObject& s, double wall) const;

  const RunOptions& options_;
  const Ranks& ranks_;
  fs::path dir_;
  std::string scene_;
  std::size_t n_particles_;
  double end_time_, dx_;
  std::unique_ptr<DomainDecomposition<dim>> decomposition_;
  std::unique_ptr<Simulation<dim>> sim_;
  OutputList<dim> outputs_;
  double history_interval_ = 0, snapshot_interval_ = 0, checkpoint_every_ = 0;  ///< [s]
  int sort_interval_ = 0;  ///< steps between cell sorts
  CheckpointIdentity identity_;
  fs::path checkpoint_file_;
  // The driver's state in a checkpoint.
  double next_history_ = 0, next_snapshot_ = 0, next_checkpoint_ = 0;  ///< [s]
  double earlier_wall_ = 0;  ///< wall time of the segments before the last restart [s]
  Progress progress_;
};

template <int dim>
SphRun<dim>::SphRun(const Parameters& parameters, const RunOptions& options, const fs::path& dir)
    : options_(options), ranks_(Ranks::world()), dir_(dir) {
  // Distributed runs repartition when the largest rank cost (particles plus their neighbour
  // candidates) exceeds the mean by this factor, checked at each candidate rebuild [-]; default
  // 1.1 (docs/sph.md, "Distributed runs"), 1 repartitions at every rebuild. Read on one rank too.
  const double imbalance_limit = parameters.get_double_in("load imbalance limit", 1.1, 1.0, 100.0);
  if (ranks_.distributed()) {
    decomposition_ = std::make_unique<DomainDecomposition<dim>>(ranks_, imbalance_limit);
  }
  Scene<dim> scene = build_own_share(parameters, decomposition_.get());
  scene_ = scene.name;
  n_particles_ = ranks_.sum(static_cast<std::uint64_t>(scene.particles.n_real));
  end_time_ = scene.end_time;
  dx_ = scene.settings.particle_spacing;
  std::ostringstream log;  // what rank 0 reports
  log << "ringfrag-sph: scene '" << scene_ << "' (" << dim << "D), " << n_particles_
      << " particles, dx = " << dx_ << " m, end time " << end_time_ << " s, " << ranks_.size()
      << " rank(s) x " << thread_count() << " thread(s)\n";
  for (const auto& m : scene.materials) log << "  " << m->describe() << "\n";
  sim_ = make_simulation(scene, decomposition_.get());
  read_schedule(parameters);
  refuse_undeclared_entries(parameters);  // a misspelt entry; a declared one unused here is noted
  for (const auto& unread : parameters.unread_entries()) {
    log << "ringfrag-sph: note: parameter '" << unread << "' is not used by this scene\n";
  }
  if (ranks_.root()) {
    std::cerr << log.str();
    write_run_info(dir_.string(), options.case_file, parameters.entries(), kVersion);
  }
  const OutputContext<dim> context{parameters, *sim_, ranks_, dir_, dx_};
  outputs_ = common_outputs(context);
  const SceneType<dim>& type = scene_type<dim>(scene_);
  if (type.add_outputs) type.add_outputs(outputs_, context);
}

template <int dim>
void SphRun<dim>::read_schedule(const Parameters& parameters) {
  history_interval_ = parameters.get_double_in("history interval", end_time_ / 400, 1e-15, 1e3);
  snapshot_interval_ = parameters.get_double_in("snapshot interval", end_time_ / 4, 1e-15, 1e3);
  sort_interval_ = static_cast<int>(parameters.get_integer("sort interval", 25, 0, 1000000));
  checkpoint_every_ = checkpoint_interval(parameters);
  // One section per rank: a restart needs the same rank count (docs/checkpoint.md).
  identity_ =
      checkpoint_identity("sph", parameters.entries(), static_cast<unsigned>(ranks_.size()));
  checkpoint_file_ = dir_ / "checkpoint.bin";
}

/// The fragments of the current state, and every output told of them.
template <int dim>
FragmentList<dim> snapshot(const Simulation<dim>& sim, OutputList<dim>& outputs) {
  FragmentList<dim> f = find_fragments_across_ranks(sim.particles(), sim.neighbours(),
                                                    sim.decomposition(), 2, &sim.cracks());
  for (auto& o : outputs) o->at_snapshot(sim, f);
  return f;
}

template <int dim>
void SphRun<dim>::start_outputs() {
  if (!options_.restart_file.empty()) {
    load_checkpoint<dim>(
        options_.restart_file, identity_, *sim_, [&](Archive& a) { transfer(a); }, ranks_);
  } else {
    for (auto& o : outputs_) o->start(*sim_);
    snapshot(*sim_, outputs_);
    next_history_ = history_interval_;
    next_snapshot_ = snapshot_interval_;
  }
  progress_.start_time = sim_->time();
  next_checkpoint_ = next_checkpoint_time(checkpoint_every_, sim_->time());
}

template <int dim>
void SphRun<dim>::transfer(Archive& a) {
  a.io(next_history_);
  a.io(next_snapshot_);
  a.io(earlier_wall_);
  for (auto& o : outputs_) o->transfer(a);
}

template <int dim>
int SphRun<dim>::advance() {
  Simulation<dim>& sim = *sim_;
  const TimeStepLimit limit = sim.time_step();
  const double dt = std::min(limit.dt, end_time_ - sim.time());
  sim.step(dt);
  if (sort_interval_ > 0 && sim.steps() % sort_interval_ == 0) sim.sort_by_cell();
  for (auto& o : outputs_) o->after_step(sim);
  if (sim.time() >= next_history_ * (1 - 1e-12)) {
    for (auto& o : outputs_) o->at_history_time(sim);
    next_history_ += history_interval_;
  }
  const bool more = sim.time() < end_time_ * (1 - 1e-12);
  if (sim.time() >= next_snapshot_ * (1 - 1e-12) && more) {
    snapshot(sim, outputs_);
    next_snapshot_ += snapshot_interval_;
  }
  progress_.report(sim.time(), end_time_, sim.steps(), dt, n_particles_, limit.particle, false);
  // The signal that stops the run, agreed by all ranks at each step boundary (one reduction of
  // one number: a signal that reaches one rank stops all of them at the same step).
  const int signal = !more                  ? 0
                     : ranks_.distributed() ? static_cast<int>(ranks_.max(double(stop_signal())))
                                            : stop_signal();
  if (signal != 0) {  // SIGTERM / SIGINT: checkpoint at this step boundary
    write_checkpoint();
  } else if (more && sim.time() >= next_checkpoint_ * (1 - 1e-12)) {
    write_checkpoint();
    next_checkpoint_ = next_checkpoint_time(checkpoint_every_, sim.time());
  }
  return signal;
}

template <int dim>
void SphRun<dim>::write_checkpoint() {
  const auto now = Clock::now();
  const double segment = progress_.seconds();
  earlier_wall_ += segment;  // the checkpoint stores the wall time up to now
  const std::vector<std::size_t> sections = save_checkpoint<dim>(
      checkpoint_file_, identity_, *sim_, [&](Archive& a) { transfer(a); }, ranks_);
  earlier_wall_ -= segment;
  if (!ranks_.root()) return;
  std::cerr << "ringfrag-sph: checkpoint at t = " << sim_->time() << " s, step " << sim_->steps()
            << ": " << checkpoint_file_.string() << " (" << fs::file_size(checkpoint_file_)
            << " bytes, ";
  if (ranks_.distributed()) {
    std::cerr << "sections of the ranks";
    for (std::size_t bytes : sections) std::cerr << ' ' << bytes;
    std::cerr << " bytes, ";
  }
  std::cerr << std::chrono::duration<double>(Clock::now() - now).count() << " s)\n";
}

template <int dim>
int SphRun<dim>::execute() {
  start_outputs();
  install_stop_handlers();
  int signal = 0;
  try {
    while (signal == 0 && sim_->time() < end_time_ * (1 - 1e-12)) signal = advance();
  } catch (const OutputError&) {
    throw;  // not a numerical failure: main() reports it with its own exit status
  } catch (const std::exception& e) {  // NaN, negative density, collapsing dt, runaway domain
    if (ranks_.distributed()) {        // the other ranks wait in an exchange: end the job
      std::cerr << "ringfrag-sph: rank " << ranks_.rank() << ": numerical failure: " << e.what()
                << "\n  the distributed run is aborted (no last snapshot); rerun on one rank to "
                   "get one.\n";
      ranks_.abort(1);
    }
    std::cerr << "ringfrag-sph: numerical failure: " << e.what() << "\n"
              << "  a last snapshot is written; reduce the time step (cfl) or check the case.\n";
    finish(RunStatus::numerical_failure);
    return 1;
  }
  finish(signal != 0 ? RunStatus::interrupted : RunStatus::completed);
  if (signal != 0 && ranks_.root()) {
    std::cerr << "ringfrag-sph: interrupted by signal " << signal << "; restart with --restart "
              << checkpoint_file_.string() << "\n";
  }
  return signal != 0 ? 128 + signal : 0;
}

template <int dim>
void SphRun<dim>::finish(RunStatus status) {
  const FragmentList<dim> fragments = snapshot(*sim_, outputs_);
  JsonObject entries(10);
  for (auto& o : outputs_) o->finish(*sim_, fragments, status, entries);
  progress_.report(sim_->time(), end_time_, sim_->steps(), 0, n_particles_, 0, true);
  JsonObject all = summary();
  for (const auto& [key, value] : entries.entries()) all.raw(key, value);
  all.text("status", status_name(status));
  add_checkpoint_entries(all, options_.restart_file,
                         status == RunStatus::interrupted ? checkpoint_file_.string() : "");
  RankZeroFile file(ranks_, dir_ / "summary.json");
  file.stream() << all.document();
  file.commit();
  if (ranks_.root()) {
    std::cerr << "ringfrag-sph: " << fragments.fragments.size() << " fragments, dust "
              << fragments.dust_mass << " kg of " << fragments.ring_mass << " kg, energy error "
              << entries.value("energy_error_rel") << ", outputs in " << dir_.string() << "\n";
  }
}

/// `mpi_wait_share`: the largest share of the wall time a rank spent inside MPI calls
/// (transfers, and waiting for the slower ranks: the load imbalance), and each rank's
/// (`mpi_wait_share_by_rank`, rank order). Collective.
template <int dim>
void SphRun<dim>::add_wait_shares(JsonObject& s, double wall) const {
  std::vector<double> shares(static_cast<std::size_t>(ranks_.size()), 0.0);
  shares[static_cast<std::size_t>(ranks_.rank())] = wall > 0 ? ranks_.wait_seconds() / wall : 0;
  ranks_.sum(shares.data(), ranks_.size());
  std::ostringstream list;
  list << std::setprecision(4) << '[';
  for (std::size_t r = 0; r < shares.size(); ++r) list << (r ? ", " : "") << shares[r];
  list << ']';
  s.number("mpi_wait_share", *std::max_element(shares.begin(), shares.end()), 4);
  s.raw("mpi_wait_share_by_rank", list.str());
}

/// The run's own summary.json entries: what ran, for how long, how fast, with what exchange.
template <int dim>
JsonObject SphRun<dim>::summary() {
  const Simulation<dim>& sim = *sim_;
  const double wall = earlier_wall_ + progress_.seconds();
  const ExchangeProfile exchange = decomposition_ ? decomposition_->profile() : ExchangeProfile{};
  double totals[5] = {exchange.seconds, exchange.bytes_sent, peak_memory_bytes(),
                      exchange.remote_ghosts, static_cast<double>(exchange.migrated)};
  ranks_.sum(totals + 1, 4);  // bytes, memory, ghosts, migrated: all ranks; seconds: rank 0's
  double particle_steps = sim.profile().particle_steps;  // active particles only
  ranks_.sum(&particle_steps, 1);
  const auto& p = sim.profile();
  JsonObject profile(10), exchanged(10), s(10);
  profile.number("neighbours", p.neighbours).number("pair_loops", p.pair_loops);
  profile.number("material", p.material).number("other", p.other);
  profile.number("neighbour_sort", sim.neighbours().sort_seconds());
  profile.number("exchange", totals[0]).number("mpi_wait", ranks_.wait_seconds());
  exchanged.number("bytes_sent", totals[1]).number("remote_ghosts", totals[3]);
  exchanged.number("migrated", totals[4]).integer("redistributions", exchange.redistributions);
  exchanged.integer("refreshes", exchange.refreshes).integer("repartitions", exchange.repartitions);
  exchanged.number("last_imbalance", exchange.last_imbalance);
  s.text("case", options_.case_file).text("scene", scene_).integer("dimension", dim);
  s.number("end_time_s", sim.time()).number("wall_time_s", wall);
  s.integer("n_particles", static_cast<std::int64_t>(n_particles_)).integer("n_steps", sim.steps());
  s.number("particle_steps", particle_steps);
  s.number("particle_steps_per_s", wall > 0 ? particle_steps / wall : 0.0);
  s.number("peak_memory_bytes_per_particle", totals[2] / n_particles_);
  s.integer("threads", thread_count()).integer("ranks", ranks_.size());
  add_wait_shares(s, wall);
  s.object("profile_s", profile).integer("neighbour_builds", p.neighbour_builds);
  return s.object("exchange", exchanged);
}

template <int dim>
int run_scene(const Parameters& parameters, const RunOptions& options, const fs::path& dir) {
  SphRun<dim> run(parameters, options, dir);
  return run.execute();
}

/// compare/plot_ring.py on the run's directory (no shell: run_support/child_process.hpp).
void plot_ring(const fs::path& dir) {
  const std::string script = RINGFRAG_SOURCE_DIR "/compare/plot_ring.py";
  if (run_program({RINGFRAG_PYTHON, script, dir.string()}, true) != 0) {
    std::cerr << "ringfrag-sph: warning: the plot script failed (" << RINGFRAG_PYTHON << " "
              << script << " " << dir.string() << ")\n";
  }
}

}  // namespace

int run_sph(const RunOptions& options) {
  Parameters parameters = Parameters::from_file(options.case_file);
  for (const auto& s : options.sets) parameters.set_assignment(s);
  set_memory_budget(memory_budget(parameters));  // the scene is refused if it cannot fit
#ifdef _OPENMP
  if (options.threads > 0) omp_set_num_threads(options.threads);
#endif
  const fs::path dir = options.output_dir.empty()
                           ? fs::path("out") / fs::path(options.case_file).stem() / "sph"
                           : fs::path(options.output_dir);
  create_output_directory(dir);
  const std::string scene = parameters.get_string("scene");
  const int dim = scene_dimension(scene);
  int code = 0;
  if (dim == 1) code = run_scene<1>(parameters, options, dir);
  if (dim == 2) code = run_scene<2>(parameters, options, dir);
  if (dim == 3) code = run_scene<3>(parameters, options, dir);
  const bool plots = dim == 2   ? scene_type<2>(scene).ring_plots
                     : dim == 3 ? scene_type<3>(scene).ring_plots
                                : false;
  if (options.plots && plots && Ranks::world().root() && fs::exists(dir / "fragments.csv")) {
    plot_ring(dir);
  }
  return code;
}

}  // namespace ringfrag::sph
