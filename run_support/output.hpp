// What a run writes, as objects, for both solvers: each output owns its files, is told of the
// run's events by the solver's driver (sph/run.cpp, fem/run.cpp) and saves and restores its own
// state for a checkpoint. `Solver` is what an output reads (the SPH Simulation, the FE
// ExplicitModel); `Snapshot` what the driver works out once per snapshot for all outputs (the
// SPH fragments; nothing in the FE).
//
// The driver calls, on every rank and in the order of its list:
//   start             once, at t = 0 of a fresh run (not after a restart);
//   after_step        after every time step;
//   at_history_time   at every history time (`history interval`);
//   at_snapshot       at every snapshot time (`snapshot interval`), at t = 0 and at the end;
//   finish            once at the end (also after a numerical failure or a signal): completes
//                     the files and adds the output's entries to summary.json;
//   transfer          when a checkpoint is written or read.
// Outputs that reduce over the ranks do so in these calls, which every rank makes.
#pragma once

#include <memory>
#include <vector>

#include "run_support/checkpoint_archive.hpp"
#include "run_support/json_object.hpp"

namespace ringfrag {

/// How a run ended, as the outputs see it at finish().
enum class RunStatus { completed, numerical_failure, interrupted };

/// summary.json's "status" of a run that ended so.
inline const char* status_name(RunStatus status) {
  switch (status) {
    case RunStatus::completed:
      return "completed";
    case RunStatus::numerical_failure:
      return "numerical failure";
    case RunStatus::interrupted:
      break;
  }
  return "interrupted";
}

template <class Solver, class Snapshot>
class Output {
 public:
  virtual ~Output() = default;
  virtual void start(const Solver&) {}
  virtual void after_step(const Solver&) {}
  virtual void at_history_time(const Solver&) {}
  virtual void at_snapshot(const Solver&, const Snapshot&) {}
  virtual void finish(const Solver&, const Snapshot&, RunStatus, JsonObject& /*summary*/) {}
  virtual void transfer(Archive&) {}
};

}  // namespace ringfrag
