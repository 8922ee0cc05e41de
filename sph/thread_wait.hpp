// How idle OpenMP threads wait, set before the OpenMP runtime starts.
//
// GCC's libgomp lets a thread that reaches a barrier spin for GOMP_SPINCOUNT iterations
// (300,000 by default with OMP_WAIT_POLICY unset, about a millisecond) before it sleeps. An
// SPH step passes about 15 barriers. When the machine runs anything else, one of our threads
// is descheduled now and then, and the other spins on its core meanwhile, taking the time
// slice its partner needs: with a compile running beside it (load average 5), a 2-thread ring
// run spent 51 % of its samples spinning in libgomp and took 42.9 s, against 20.5 s with
// OMP_WAIT_POLICY=passive and 20.3 s with GOMP_SPINCOUNT=10000 (docs/benchmarks.md,
// session 4). libgomp reads these variables when it is loaded, before main, so they cannot be
// set from within the program: the process sets the shorter spin in its environment and
// re-executes itself, once, before anything else happens (before MPI_Init).
#pragma once

namespace ringfrag::sph {

/// Spin count set when the user set neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT.
inline constexpr const char* kDefaultSpinCount = "10000";

/// If neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set (nor RINGFRAG_KEEP_OPENMP_WAIT, the
/// opt-out, e.g. for debuggers), sets GOMP_SPINCOUNT = kDefaultSpinCount and re-executes the
/// program with the same arguments; returns only if nothing was to be done or exec failed
/// (then the run goes on with libgomp's default).
void shorten_openmp_spin_wait(char** argv);

}  // namespace ringfrag::sph
