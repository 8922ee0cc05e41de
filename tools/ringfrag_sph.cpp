// ringfrag-sph: the SPH production solver (see sph/run.hpp for its outputs). Runs on one or
// more MPI ranks (mpirun -np R ringfrag-sph ...; docs/sph.md, "Distributed runs"), each with
// OpenMP threads; started without mpirun it is one rank.
#include <mpi.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "run_support/command_line.hpp"
#include "shared_materials/parameters.hpp"
#include "sph/run.hpp"
#include "sph/thread_wait.hpp"

namespace {

const std::string kUsage = R"(usage: [mpirun -np RANKS] ringfrag-sph CASE [-o DIR] [--dx METRES]
                    [--end-time SECONDS] [--threads N] [--set NAME=VALUE ...] [--no-plot]
                    [--restart FILE] [--memory-limit BYTES]

Runs the SPH scene of CASE (cases/*.prm) to its end time. DIR defaults to out/<case name>/sph.
--threads sets the OpenMP threads of each MPI rank (a whole number from 1 to 1024).
--set overrides any case parameter, e.g. --set steel/damage=none --set steel/initial damage max=0.3
--dx X and --end-time X are short for --set dx=X and --set "end time=X"; the overrides apply in
command-line order and pass the same ranges as the case file's entries.
--restart continues from a checkpoint (DIR/checkpoint.bin, written every `checkpoint interval`
of simulated time and on SIGTERM/SIGINT); give the same CASE, --dx, --end-time and --set as the
run that wrote it (docs/checkpoint.md).
)" + ringfrag::solver_usage_tail("PARTICLES x 4 kB");

/// The most OpenMP threads a rank may ask for (--threads).
constexpr long kMaxThreads = 1024;

/// The options of kUsage into RunOptions; false after --help.
bool parse(int argc, char** argv, ringfrag::sph::RunOptions& o) {
  ringfrag::CommandLine line;
  line.option("-o", [&](const std::string& v) { o.output_dir = v; });
  ringfrag::case_entry_option(line, "--dx", "dx", o.sets);
  ringfrag::case_entry_option(line, "--end-time", "end time", o.sets);
  ringfrag::case_entry_option(line, "--memory-limit", "memory limit", o.sets);
  line.option("--threads", [&](const std::string& v) {
    o.threads = static_cast<int>(ringfrag::whole_number("--threads", v, 1, kMaxThreads));
  });
  line.option("--set", [&](const std::string& v) { o.sets.push_back(v); });
  line.option("--restart", [&](const std::string& v) { o.restart_file = v; });
  line.flag("--no-plot", [&] { o.plots = false; });
  return line.parse(argc, argv, kUsage, o.case_file);
}

}  // namespace

int main(int argc, char** argv) {
  ringfrag::sph::shorten_openmp_spin_wait(argv);  // may re-execute the program, once
  // MPI calls come from the main thread only, outside the OpenMP parallel regions.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int code = 0;
  try {
    ringfrag::sph::RunOptions options;
    code = parse(argc, argv, options) ? ringfrag::sph::run_sph(options) : 0;
  } catch (const ringfrag::InputError& e) {
    // Every rank reads the same input and stops at the same entry: rank 0 says which.
    if (rank == 0) std::cerr << "ringfrag-sph: error: " << e.what() << "\n";
    code = ringfrag::kExitInputError;
  } catch (const ringfrag::OutputError& e) {
    std::cerr << "ringfrag-sph: output error: " << e.what()
              << "\n  the outputs completed before stay in place.\n";
    if (size > 1) MPI_Abort(MPI_COMM_WORLD, ringfrag::kExitOutputError);  // ranks may wait
    // No MPI_Finalize: its HDF5 clean-up would close the snapshot file whose close has just
    // failed, and crash.
    std::cerr.flush();
    std::_Exit(ringfrag::kExitOutputError);
  } catch (const std::exception& e) {
    std::cerr << "ringfrag-sph: " << (size > 1 ? "rank " + std::to_string(rank) + " " : "")
              << "failed: " << e.what() << "\n";
    if (size > 1) MPI_Abort(MPI_COMM_WORLD, 1);  // the other ranks may wait in an exchange
    code = ringfrag::kExitNumericalFailure;
  }
  MPI_Finalize();
  return code;
}
