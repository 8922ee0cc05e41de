#include "run_support/stop_signal.hpp"

#include <csignal>

namespace ringfrag {
namespace {

volatile std::sig_atomic_t received = 0;

void record_signal(int signal) { received = signal; }

}  // namespace

void install_stop_handlers() {
  struct sigaction action = {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;  // the second signal kills; I/O is resumed
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

int stop_signal() { return received; }

}  // namespace ringfrag
