// A stop request by SIGTERM (a batch system's time limit, `kill`) or SIGINT (Ctrl-C): the
// handler only records the signal; the solvers' step loops look at it at each step boundary,
// write a checkpoint there and exit (docs/checkpoint.md). A second signal of the same kind
// ends the process at once (the handler is reset to the default after the first).
#pragma once

namespace ringfrag {

/// Installs the handlers for SIGTERM and SIGINT.
void install_stop_handlers();

/// The signal received since install_stop_handlers(), 0 if none.
int stop_signal();

}  // namespace ringfrag
