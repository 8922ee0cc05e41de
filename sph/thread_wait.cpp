#include "sph/thread_wait.hpp"

#include <unistd.h>

#include <cstdlib>

namespace ringfrag::sph {

void shorten_openmp_spin_wait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT") ||
      std::getenv("RINGFRAG_KEEP_OPENMP_WAIT")) {
    return;
  }
  if (setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: go on as we are
}

}  // namespace ringfrag::sph
