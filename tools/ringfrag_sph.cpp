// ringfrag-sph: the SPH production solver (see sph/run.hpp for its outputs). Runs on one or
// more MPI ranks (mpirun -np R ringfrag-sph ...; docs/sph.md, "Distributed runs"), each with
// OpenMP threads; started without mpirun it is one rank.
#include <mpi.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "shared_materials/parameters.hpp"
#include "sph/run.hpp"
#include "sph/thread_wait.hpp"

namespace {

const char* kUsage = R"(usage: [mpirun -np RANKS] ringfrag-sph CASE [-o DIR] [--dx METRES]
                    [--end-time SECONDS] [--threads N] [--set NAME=VALUE ...] [--no-plot]
                    [--restart FILE]

Runs the SPH scene of CASE (cases/*.prm) to its end time. DIR defaults to out/<case name>/sph.
--threads sets the OpenMP threads of each MPI rank.
--set overrides any case parameter, e.g. --set steel/damage=none --set steel/initial damage max=0.3
--restart continues from a checkpoint (DIR/checkpoint.bin, written every `checkpoint interval`
of simulated time and on SIGTERM/SIGINT); give the same CASE, --dx, --end-time and --set as the
run that wrote it (docs/checkpoint.md).
Exit status: 0 completed, 1 numerical failure, 2 bad input, 128 + signal number when stopped by
SIGTERM/SIGINT after writing a checkpoint.
)";

double number(const std::string& option, const std::string& text) {
  double v = 0;
  if (!ringfrag::parse_finite_number(text, v) || !(v > 0)) {
    throw ringfrag::InputError(option + " expects a positive number, got '" + text + "'");
  }
  return v;
}

ringfrag::sph::RunOptions parse(int argc, char** argv) {
  ringfrag::sph::RunOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ringfrag::InputError("option " + arg + " needs a value");
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      MPI_Finalize();
      std::exit(0);
    } else if (arg == "-o")
      o.output_dir = value();
    else if (arg == "--dx")
      o.dx = number(arg, value());
    else if (arg == "--end-time")
      o.end_time = number(arg, value());
    else if (arg == "--threads")
      o.threads = static_cast<int>(number(arg, value()));
    else if (arg == "--set")
      o.sets.push_back(value());
    else if (arg == "--no-plot")
      o.plots = false;
    else if (arg == "--restart")
      o.restart_file = value();
    else if (!arg.empty() && arg[0] != '-' && o.case_file.empty())
      o.case_file = arg;
    else
      throw ringfrag::InputError("unknown option '" + arg + "' (see --help)");
  }
  if (o.case_file.empty()) throw ringfrag::InputError("no case file given (see --help)");
  return o;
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
    code = ringfrag::sph::run_sph(parse(argc, argv));
  } catch (const ringfrag::InputError& e) {
    // Every rank reads the same input and stops at the same entry: rank 0 says which.
    if (rank == 0) std::cerr << "ringfrag-sph: error: " << e.what() << "\n";
    code = 2;
  } catch (const std::exception& e) {
    std::cerr << "ringfrag-sph: " << (size > 1 ? "rank " + std::to_string(rank) + " " : "")
              << "failed: " << e.what() << "\n";
    if (size > 1) MPI_Abort(MPI_COMM_WORLD, 1);  // the other ranks may wait in an exchange
    code = 1;
  }
  MPI_Finalize();
  return code;
}
