// ringfrag-fem's driver: reads a case, runs the FE scene to its end time and writes its outputs
// (fem/outputs.hpp: history.csv, mesh/, points.csv) and summary.json (n_elements, n_eroded,
// first_erosion_time_s, wall_time_s, element_steps_per_s, energy_error_rel, ...) into DIR
// (default out/<case name>/fem). Files are written under a temporary name and renamed, so they
// are complete or absent.
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

namespace ringfrag::fem {

struct RunOptions {
  std::string case_file;
  std::string output_dir;  ///< empty: out/<case name>/fem
  /// NAME=VALUE overrides of case entries, in order (--set; --h X is fem/element size=X,
  /// --end-time X is end time=X): they pass the same declared ranges as the case file's.
  std::vector<std::string> sets;
  std::string restart_file;  ///< non-empty: continue from this checkpoint (docs/checkpoint.md)
};

/// Runs the case; returns the process exit status. Collective over `comm`.
int run(const RunOptions& options, MPI_Comm comm);

}  // namespace ringfrag::fem
