// How the per-particle and per-pair arrays grow. A distributed run changes their sizes at every
// rebuild (migration, remote ghosts), and std::vector::resize then doubles the capacity of any
// array that grows by even one entry: up to twice each particle and scratch array in reserved
// heap (heaptrack's peak; resident memory is not raised, untouched capacity is never paged in:
// docs/sph.md "Memory"). Both functions grow to the size asked plus 1/16, so that the next few
// rebuilds fit, and never shrink.
#pragma once

#include <cstddef>
#include <vector>

namespace ringfrag::sph {

/// v.resize(n) for an array whose contents are about to be rewritten: one that has to grow
/// beyond its capacity is freed first, not copied (a rebuild's new candidate lists would
/// otherwise hold the old and the new arrays at once, the peak of a rank's memory).
template <class T>
void resize_discarding(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) {
    std::vector<T>().swap(v);
    v.reserve(n + n / 16);
  }
  v.resize(n);
}

/// v.resize(n), keeping the first min(n, size) entries.
template <class T>
void resize_keeping(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 16);
  v.resize(n);
}

}  // namespace ringfrag::sph
