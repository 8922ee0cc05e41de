// ringfrag-sph: runs one case file to its end time and writes its outputs.
//
//   history.csv     ring and energy diagnostics at the history interval (sph/diagnostics.hpp)
//   fragments.csv   the fragments at the end time, heaviest first (sph/fragments.hpp)
//   summary.json    counts, masses, first failure, wall time, speed, energy error
//   profile.csv     1D scenes: the particles' x, density, velocity, pressure, energy at the end
//   snapshots/      HDF5 + XDMF at the snapshot interval (ParaView opens snapshot.xdmf)
//   run_info.json   case file, code version and every parameter
//   ring.png        expansion history and fragment mass distribution (scenes with a ring)
//   bore_pressure.csv  ring scene: products' pressure on the bore per axial bin (docs/sph.md)
#pragma once

#include <string>
#include <vector>

namespace ringfrag::sph {

struct RunOptions {
  std::string case_file;
  std::string output_dir;  ///< empty: out/<case name>/sph
  int threads = 0;         ///< 0: OpenMP's default
  /// NAME=VALUE overrides of case entries, in order (--set; --dx X is dx=X, --end-time X is
  /// end time=X): they pass the same declared ranges as the case file's entries.
  std::vector<std::string> sets;
  bool plots = true;
  std::string restart_file;  ///< non-empty: continue from this checkpoint (docs/checkpoint.md)
};

/// Runs the case; returns the process exit code (0 ok, 1 numerical failure). InputError
/// propagates for bad input.
int run_sph(const RunOptions& options);

}  // namespace ringfrag::sph
