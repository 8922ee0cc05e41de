#include "sph/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "run_support/atomic_file.hpp"
#include "run_support/stop_signal.hpp"
#include "sph/checkpoint.hpp"
#include "sph/diagnostics.hpp"
#include "sph/fragments.hpp"
#include "sph/output/snapshot_writer.hpp"
#include "sph/parallel/distributed_fragments.hpp"
#include "sph/parallel/domain_decomposition.hpp"
#include "sph/parallel/rank_zero_file.hpp"
#include "sph/scene.hpp"

namespace ringfrag::sph {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kVersion = "ringfrag 0.1.0";

std::string case_name_of(const std::string& file) { return fs::path(file).stem().string(); }

template <int dim>
void write_fragments(const fs::path& dir, const FragmentList<dim>& list) {
  AtomicFile f(dir / "fragments.csv");
  f.stream() << "fragment_id,mass_kg,n_particles,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n";
  for (std::size_t i = 0; i < list.fragments.size(); ++i) {
    const Fragment<dim>& g = list.fragments[i];
    Vector3 x = Vector3::Zero(), v = Vector3::Zero();
    x.head<dim>() = g.centre;
    v.head<dim>() = g.velocity;
    f.stream() << i << ',' << g.mass << ',' << g.particles << ',' << x[0] << ',' << x[1] << ','
               << x[2] << ',' << v[0] << ',' << v[1] << ',' << v[2] << '\n';
  }
  f.commit();
}

/// The active particles' profile, gathered from every rank and written by rank 0 in global id
/// order.
template <int dim>
void write_profile(const fs::path& dir, const Particles<dim>& p, const Ranks& ranks) {
  constexpr int kColumns = 8;  // id first, for the order
  std::vector<double> rows;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (!p.active[a]) continue;
    rows.insert(rows.end(), {static_cast<double>(p.id[a]), p.position[a][0], p.density[a],
                             p.velocity[a][0], p.pressure[a], p.specific_energy[a],
                             p.history[a].plastic_strain, p.history[a].damage});
  }
  std::vector<char> bytes(rows.size() * sizeof(double));
  std::memcpy(bytes.data(), rows.data(), bytes.size());
  std::vector<int> sizes;
  bytes = ranks.gather(bytes, sizes);
  if (!ranks.root()) return;
  rows.resize(bytes.size() / sizeof(double));
  std::memcpy(rows.data(), bytes.data(), bytes.size());
  std::vector<std::size_t> order(rows.size() / kColumns);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return rows[i * kColumns] < rows[j * kColumns]; });
  AtomicFile f(dir / "profile.csv");
  f.stream() << "x_m,density_kgpm3,velocity_mps,pressure_pa,specific_energy_jpkg,"
                "equivalent_plastic_strain,damage\n";
  for (std::size_t i : order) {
    for (int c = 1; c < kColumns; ++c)
      f.stream() << rows[i * kColumns + c] << (c + 1 < kColumns ? ',' : '\n');
  }
  f.commit();
}

/// Snapshot of all real particles (positions padded to 3D).
template <int dim>
void write_snapshot(SnapshotWriter& writer, const Simulation<dim>& sim,
                    const std::vector<int>& fragment_of) {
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
    if (a < fragment_of.size()) fragment[a] = fragment_of[a];
  }
  writer.write(sim.time(), sim.steps(), n, x.data(),
               {{"velocity", 3, v.data()},
                {"density", 1, p.density.data()},
                {"pressure", 1, p.pressure.data()},
                {"stress", 9, stress.data()},
                {"plastic_strain", 1, eps.data()},
                {"damage", 1, damage.data()},
                {"temperature", 1, temp.data()}},
               {{"material", material.data()},
                {"fragment_id", fragment.data()},
                {"active", active.data()},
                {"id", id.data()}});
}

/// Taylor bar: final length (axial extent) and largest diameter over the active particles, each
/// plus one particle spacing (a particle stands for a cell of edge dx: the initial bar measures
/// exactly its nominal length and diameter this way).
template <int dim>
std::string bar_dimensions(const Particles<dim>& p, const std::string& scene, double dx) {
  if (scene != "taylor bar" || dim != 3) return "";
  double extent[3] = {INFINITY, INFINITY, 0};  // z min, -z max, -r max: minima over the ranks
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (!p.active[a]) continue;
    extent[0] = std::min(extent[0], p.position[a][dim - 1]);
    extent[1] = std::min(extent[1], -p.position[a][dim - 1]);
    extent[2] =
        std::min(extent[2], -std::hypot(p.position[a][0], dim > 1 ? p.position[a][1] : 0.0));
  }
  Ranks::world().min(extent, 3);
  const double z_min = extent[0], z_max = -extent[1], r_max = -extent[2];
  std::ostringstream out;
  out.precision(10);
  out << ",\n  \"final_length_m\": " << z_max - z_min + dx
      << ",\n  \"max_diameter_m\": " << 2 * r_max + dx;
  return out.str();
}

int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// Peak resident memory of this process [bytes] (Linux /proc/self/status VmHWM), 0 if unknown.
double peak_memory_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return kib * 1024.0;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0;
}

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
    const double wall = std::chrono::duration<double>(now - start).count();
    const double eta = t > start_time ? wall * (end - t) / (t - start_time) : 0;
    std::cerr << std::setprecision(4) << "ringfrag-sph: t = " << t * 1e6 << " us / " << end * 1e6
              << " us, step " << step << ", dt = " << dt * 1e9 << " ns (particle id " << limiting
              << "), " << n << " particles, wall " << wall << " s, ETA " << eta << " s\n";
  }
};

template <int dim>
int run_scene(const Parameters& parameters, const RunOptions& options, const fs::path& dir) {
  const Ranks& ranks = Ranks::world();
  Scene<dim> scene = build_scene<dim>(parameters);  // the whole scene on every rank
  const std::size_t n_particles = scene.particles.n_real;
  const double end_time = scene.end_time;
  std::ostringstream log;  // what rank 0 reports
  log << "ringfrag-sph: scene '" << scene.name << "' (" << dim << "D), " << n_particles
      << " particles, dx = " << scene.settings.particle_spacing << " m, end time " << end_time
      << " s, " << ranks.size() << " rank(s) x " << thread_count() << " thread(s)\n";
  for (const auto& m : scene.materials) log << "  " << m->describe() << "\n";
  // Distributed: each rank keeps its share (docs/sph.md, "Distributed runs").
  // Distributed runs repartition when the largest rank cost (particles plus their neighbour
  // candidates) exceeds the mean by this factor, checked at each candidate rebuild [-]; default
  // 1.1 (docs/sph.md, "Distributed runs"), 1 repartitions at every rebuild. Read on one rank too.
  const double imbalance_limit = parameters.get_double_in("load imbalance limit", 1.1, 1.0, 100.0);
  std::unique_ptr<DomainDecomposition<dim>> decomposition;
  if (ranks.distributed()) {
    decomposition = std::make_unique<DomainDecomposition<dim>>(ranks, imbalance_limit);
    decomposition->keep_own_share(scene.particles);
  }
  Simulation<dim> sim(std::move(scene.particles), std::move(scene.materials),
                      std::move(scene.numerics), std::move(scene.boundaries), scene.settings);
  sim.distribute(decomposition.get());
  sim.initialise();

  const double history_interval =
      parameters.get_double_in("history interval", end_time / 400, 1e-15, 1e3);
  const double snapshot_interval =
      parameters.get_double_in("snapshot interval", end_time / 4, 1e-15, 1e3);
  const int sort_interval = static_cast<int>(parameters.get_integer("sort interval", 25));
  const double checkpoint_every = checkpoint_interval(parameters);
  // One section per rank: a restart needs the same rank count (docs/checkpoint.md).
  const CheckpointIdentity identity =
      checkpoint_identity("sph", parameters.entries(), static_cast<unsigned>(ranks.size()));
  const fs::path checkpoint_file = dir / "checkpoint.bin";
  for (const auto& unread : parameters.unread_entries()) {
    log << "ringfrag-sph: note: parameter '" << unread << "' is not used by this scene\n";
  }
  if (ranks.root()) {
    std::cerr << log.str();
    write_run_info(dir.string(), options.case_file, parameters.entries(), kVersion);
  }

  RankZeroFile history(ranks, dir / "history.csv");
  SnapshotWriter snapshots((dir / "snapshots").string(), "snapshot", ranks.distributed());
  // The driver's state; a restart replaces it, the simulation's and the snapshot series' by
  // the checkpoint's (sph/checkpoint.hpp).
  DriverState run;
  const bool restart = !options.restart_file.empty();
  if (!restart) {
    run.first = measure(sim);
    history.stream() << history_header() << '\n' << history_line(run.first) << '\n';
  }
  const HistoryRow& first = run.first;
  // The ring on its charge records the products' pressure on the bore at every history time
  // (bore_pressure.csv, docs/sph.md): the table a pressure-driven run can replay.
  std::optional<RankZeroFile> bore_file;
  BoreBins bore;
  auto record_bore = [&]() {
    if constexpr (dim == 3) {
      if (bore_file) {
        bore_file->stream() << bore_pressure_lines(sim.time(), bore,
                                                   bore_pressure_profile(sim.particles(), bore));
      }
    }
  };
  if constexpr (dim == 3) {
    if (scene.name == "ring") {
      bore = bore_bins(sim.particles(), scene.settings.particle_spacing);
      bore_file.emplace(ranks, dir / "bore_pressure.csv");
      if (!restart) {
        bore_file->stream() << bore_pressure_header() << '\n';
        record_bore();
      }
    }
  }
  // The fragment list at every snapshot: shows whether it has settled by the end time.
  RankZeroFile fragment_count(ranks, dir / "fragment_count.csv");
  if (!restart) {
    fragment_count.stream() << "time_s,n_fragments,largest_fragment_kg,dust_mass_kg\n";
  }
  auto snapshot = [&]() {
    const FragmentList<dim> f = find_fragments_across_ranks(sim.particles(), ranks);
    fragment_count.stream() << sim.time() << ',' << f.fragments.size() << ','
                            << (f.fragments.empty() ? 0.0 : f.fragments[0].mass) << ','
                            << f.dust_mass << '\n';
    write_snapshot(snapshots, sim, f.fragment_of);
    return f;
  };
  if (restart) {  // after the bore's bins, which are of the initial ring
    load_checkpoint<dim>(options.restart_file, identity, sim, snapshots, run, ranks);
    history.stream() << run.history;
    if (bore_file) bore_file->stream() << run.bore_pressure;
    fragment_count.stream() << run.fragment_count;
  } else {
    snapshot();
    run.next_history = history_interval;
    run.next_snapshot = snapshot_interval;
    // The energy error is the largest drift of the total energy relative to the larger of the
    // initial total energy and the largest kinetic energy of the run (a pressure-driven scene
    // starts with zero energy).
    run.reference_energy = std::max(std::fabs(first.total_energy), first.kinetic_energy);
  }
  double &next_history = run.next_history, &next_snapshot = run.next_snapshot;
  double &first_failure = run.first_failure, &max_energy_drift = run.max_energy_drift;
  double& reference_energy = run.reference_energy;
  auto track_energy = [&](const HistoryRow& row) {
    reference_energy = std::max(reference_energy, row.kinetic_energy);
    max_energy_drift = std::max(max_energy_drift, std::fabs(row.total_energy - first.total_energy));
  };
  Progress progress;
  progress.start_time = sim.time();
  double next_checkpoint = next_checkpoint_time(checkpoint_every, sim.time());
  int exit_code = 0;
  std::string failure;
  auto write_checkpoint_now = [&]() {
    const auto now = Clock::now();
    const double segment = std::chrono::duration<double>(now - progress.start).count();
    run.wall_time += segment;  // the checkpoint stores the wall time up to now
    run.history = history.contents();
    run.bore_pressure = bore_file ? bore_file->contents() : "";
    run.fragment_count = fragment_count.contents();
    const std::vector<std::size_t> sections =
        save_checkpoint<dim>(checkpoint_file, identity, sim, snapshots, run, ranks);
    run.wall_time -= segment;
    if (!ranks.root()) return;
    std::cerr << "ringfrag-sph: checkpoint at t = " << sim.time() << " s, step " << sim.steps()
              << ": " << checkpoint_file.string() << " (" << fs::file_size(checkpoint_file)
              << " bytes, ";
    if (ranks.distributed()) {
      std::cerr << "sections of the ranks";
      for (std::size_t bytes : sections) std::cerr << ' ' << bytes;
      std::cerr << " bytes, ";
    }
    std::cerr << std::chrono::duration<double>(Clock::now() - now).count() << " s)\n";
  };
  // The signal that stops the run, agreed by all ranks at each step boundary (one reduction of
  // one number: a signal that reaches one rank stops all of them at the same step).
  auto agreed_stop_signal = [&]() {
    return ranks.distributed() ? static_cast<int>(ranks.max(static_cast<double>(stop_signal())))
                               : stop_signal();
  };
  install_stop_handlers();
  try {
    while (sim.time() < end_time * (1 - 1e-12)) {
      const TimeStepLimit limit = sim.time_step();
      const double dt = std::min(limit.dt, end_time - sim.time());
      sim.step(dt);
      if (sort_interval > 0 && sim.steps() % sort_interval == 0) sim.sort_by_cell();
      if (first_failure < 0) {  // this rank's; the run's is the earliest over the ranks
        const Particles<dim>& p = sim.particles();
        for (std::size_t a = 0; a < p.n_real; ++a) {
          if (p.role[a] == Role::ring && p.history[a].failed) {
            first_failure = sim.time();
            break;
          }
        }
      }
      if (sim.time() >= next_history * (1 - 1e-12)) {
        const HistoryRow row = measure(sim);
        history.stream() << history_line(row) << '\n';
        record_bore();
        track_energy(row);
        next_history += history_interval;
      }
      if (sim.time() >= next_snapshot * (1 - 1e-12) && sim.time() < end_time * (1 - 1e-12)) {
        snapshot();
        next_snapshot += snapshot_interval;
      }
      progress.report(sim.time(), end_time, sim.steps(), dt, n_particles, limit.particle, false);
      const bool more = sim.time() < end_time * (1 - 1e-12);
      const int signal = more ? agreed_stop_signal() : 0;
      if (signal != 0) {  // SIGTERM / SIGINT: checkpoint at this step boundary
        write_checkpoint_now();
        exit_code = 128 + signal;
        break;
      }
      if (more && sim.time() >= next_checkpoint * (1 - 1e-12)) {
        write_checkpoint_now();
        next_checkpoint = next_checkpoint_time(checkpoint_every, sim.time());
      }
    }
  } catch (const std::exception& e) {  // NaN, negative density, collapsing dt, runaway domain
    failure = e.what();
    if (ranks.distributed()) {  // the other ranks wait in an exchange: end the job
      std::cerr << "ringfrag-sph: rank " << ranks.rank() << ": numerical failure: " << failure
                << "\n  the distributed run is aborted (no last snapshot); rerun on one rank to "
                   "get one.\n";
      ranks.abort(1);
    }
    std::cerr << "ringfrag-sph: numerical failure: " << failure << "\n"
              << "  a last snapshot is written; reduce the time step (cfl) or check the case.\n";
    exit_code = 1;
  }
  if (ranks.distributed()) {  // a failed particle stays failed (and may have migrated since)
    first_failure = ranks.min(first_failure < 0 ? INFINITY : first_failure);
    if (!std::isfinite(first_failure)) first_failure = -1;
  }
  const HistoryRow last = measure(sim);
  if (exit_code != 1 && last.time > first.time) track_energy(last);
  const double max_energy_error = reference_energy > 0 ? max_energy_drift / reference_energy : 0;
  const FragmentList<dim> fragments = snapshot();
  history.commit();
  if (bore_file) bore_file->commit();
  fragment_count.commit();
  if (ranks.root()) write_fragments(dir, fragments);
  if (dim == 1) write_profile(dir, sim.particles(), ranks);

  const double wall =
      run.wall_time + std::chrono::duration<double>(Clock::now() - progress.start).count();
  progress.report(sim.time(), end_time, sim.steps(), 0, n_particles, 0, true);
  const ExchangeProfile exchange = decomposition ? decomposition->profile() : ExchangeProfile{};
  double exchange_totals[5] = {exchange.seconds, exchange.bytes_sent, peak_memory_bytes(),
                               exchange.remote_ghosts, static_cast<double>(exchange.migrated)};
  ranks.sum(exchange_totals + 1, 4);  // bytes, memory, ghosts, migrated: all ranks; seconds: 0's
  double particle_steps = sim.profile().particle_steps;  // active particles only
  ranks.sum(&particle_steps, 1);
  const std::string bar =
      bar_dimensions(sim.particles(), scene.name, scene.settings.particle_spacing);
  RankZeroFile summary(ranks, dir / "summary.json");
  auto& s = summary.stream();
  s << "{\n  \"case\": \"" << options.case_file << "\",\n  \"scene\": \"" << scene.name
    << "\",\n  \"dimension\": " << dim << ",\n  \"n_fragments\": " << fragments.fragments.size()
    << ",\n  \"largest_fragment_kg\": "
    << (fragments.fragments.empty() ? 0.0 : fragments.fragments[0].mass)
    << ",\n  \"ring_mass_kg\": " << fragments.ring_mass
    << ",\n  \"dust_mass_kg\": " << fragments.dust_mass << ",\n  \"first_failure_time_s\": ";
  // Full precision (std::to_string would round to 1e-6 s, the size of the compared windows).
  if (first_failure < 0) {
    s << "null";
  } else {
    s << first_failure;
  }
  s << ",\n  \"end_time_s\": " << sim.time() << ",\n  \"wall_time_s\": " << wall
    << ",\n  \"n_particles\": " << n_particles << ",\n  \"n_steps\": " << sim.steps()
    << ",\n  \"particle_steps\": " << particle_steps
    << ",\n  \"particle_steps_per_s\": " << (wall > 0 ? particle_steps / wall : 0.0) << bar
    << ",\n  \"peak_memory_bytes_per_particle\": " << exchange_totals[2] / n_particles
    << ",\n  \"threads\": " << thread_count() << ",\n  \"ranks\": " << ranks.size()
    << ",\n  \"energy_error_rel\": " << max_energy_error
    << ",\n  \"final_max_pressure_pa\": " << last.max_pressure
    << ",\n  \"profile_s\": {\"neighbours\": " << sim.profile().neighbours
    << ", \"pair_loops\": " << sim.profile().pair_loops
    << ", \"material\": " << sim.profile().material << ", \"other\": " << sim.profile().other
    << ", \"neighbour_sort\": " << sim.neighbours().sort_seconds()
    << ", \"exchange\": " << exchange_totals[0] << ", \"mpi_wait\": " << ranks.wait_seconds()
    << "},\n  \"neighbour_builds\": " << sim.profile().neighbour_builds
    << ",\n  \"exchange\": {\"bytes_sent\": " << exchange_totals[1]
    << ", \"remote_ghosts\": " << exchange_totals[3] << ", \"migrated\": " << exchange_totals[4]
    << ", \"redistributions\": " << exchange.redistributions
    << ", \"refreshes\": " << exchange.refreshes << ", \"repartitions\": " << exchange.repartitions
    << ", \"last_imbalance\": " << exchange.last_imbalance << "},\n  \"status\": \""
    << (exit_code == 0   ? "completed"
        : exit_code == 1 ? "numerical failure"
                         : "interrupted")
    << "\""
    << checkpoint_summary_entries(options.restart_file,
                                  exit_code > 1 ? checkpoint_file.string() : "")
    << "\n}\n";
  summary.commit();
  if (ranks.root()) {
    std::cerr << "ringfrag-sph: " << fragments.fragments.size() << " fragments, dust "
              << fragments.dust_mass << " kg of " << fragments.ring_mass << " kg, energy error "
              << max_energy_error << ", outputs in " << dir.string() << "\n";
  }
  return exit_code;
}

}  // namespace

int run_sph(const RunOptions& options) {
  Parameters parameters = Parameters::from_file(options.case_file);
  for (const auto& s : options.sets) parameters.set_assignment(s);
  if (options.dx > 0) {
    std::ostringstream dx;
    dx.precision(17);
    dx << options.dx;
    parameters.set("dx", dx.str());
  }
  if (options.end_time > 0) {
    std::ostringstream t;
    t.precision(17);
    t << options.end_time;
    parameters.set("end time", t.str());
  }
#ifdef _OPENMP
  if (options.threads > 0) omp_set_num_threads(options.threads);
#endif
  const fs::path dir = options.output_dir.empty()
                           ? fs::path("out") / case_name_of(options.case_file) / "sph"
                           : fs::path(options.output_dir);
  fs::create_directories(dir);
  const std::string scene = parameters.get_string("scene");
  const int dim = scene_dimension(scene);
  int code = 0;
  if (dim == 1) code = run_scene<1>(parameters, options, dir);
  if (dim == 2) code = run_scene<2>(parameters, options, dir);
  if (dim == 3) code = run_scene<3>(parameters, options, dir);
  if (options.plots && Ranks::world().root() && fs::exists(dir / "fragments.csv") &&
      (scene == "ring" || scene == "gurney" || scene == "ring pressure")) {
    const std::string command = std::string(RINGFRAG_PYTHON) +
                                " '" RINGFRAG_SOURCE_DIR "/compare/plot_ring.py' '" + dir.string() +
                                "' > /dev/null";
    if (std::system(command.c_str()) != 0) {
      std::cerr << "ringfrag-sph: warning: the plot script failed (" << command << ")\n";
    }
  }
  return code;
}

}  // namespace ringfrag::sph
