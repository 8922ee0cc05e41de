// The MPI ranks of a distributed SPH run (MPI_COMM_WORLD), and the few collective operations
// the solver needs: reductions, byte exchanges between ranks, gathers to rank 0.
//
// Without MPI initialised (unit tests, tools that never call MPI_Init) it is one rank and
// every operation is the identity, so serial code calls the same functions.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <type_traits>
#include <vector>

namespace ringfrag::sph {

class Ranks {
 public:
  /// MPI_COMM_WORLD if MPI is initialised, else a single rank.
  static const Ranks& world();
  /// One rank, whether or not MPI is initialised (a serial computation inside a distributed run).
  static const Ranks& single();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  bool distributed() const { return size_ > 1; }

  /// Element-wise reductions over the ranks, in place; every rank gets the result.
  void sum(double* values, int count) const;
  void max(double* values, int count) const;
  void min(double* values, int count) const;
  double sum(double value) const;
  double max(double value) const;
  double min(double value) const;
  std::uint64_t sum(std::uint64_t value) const;
  void sum(std::uint64_t* values, int count) const;
  std::uint64_t max(std::uint64_t value) const;
  bool any(bool value) const;
  /// Sum of `value` over the ranks below this one.
  std::uint64_t exclusive_prefix_sum(std::uint64_t value) const;
  /// The smallest `value` over the ranks and, of the ranks holding it, the smallest `tag`.
  void min_with_tag(double& value, std::uint64_t& tag) const;

  /// Sends send[r] to rank r and returns what every rank sent to this one (received[r] from
  /// rank r). With `sizes_known`, received[r] already has the size rank r sends (a repeated
  /// exchange of a fixed pattern); else the sizes are exchanged first (one all-to-all of
  /// counts). Only the ranks with something to send talk to each other.
  void exchange(const std::vector<std::vector<char>>& send,
                std::vector<std::vector<char>>& received, bool sizes_known) const;

  /// Concatenation of every rank's bytes on rank 0 in rank order, with the per-rank sizes
  /// (empty on the other ranks).
  std::vector<char> gather(const std::vector<char>& local, std::vector<int>& sizes) const;
  /// Every rank's `local` (the same count on every rank), concatenated in rank order, on
  /// every rank.
  std::vector<std::uint64_t> all_gather(const std::vector<std::uint64_t>& local) const;
  /// Rank 0's bytes to every rank.
  void broadcast(std::vector<char>& bytes) const;
  /// Every rank's plain (trivially copyable) records on rank 0 in rank order (empty on the
  /// other ranks); with `everywhere`, on every rank.
  template <class T>
  std::vector<T> gather_records(const std::vector<T>& local, bool everywhere = false) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<char> bytes(local.size() * sizeof(T));
    if (!bytes.empty()) std::memcpy(bytes.data(), local.data(), bytes.size());
    std::vector<int> sizes;
    bytes = gather(bytes, sizes);
    if (everywhere) broadcast(bytes);
    std::vector<T> all(bytes.size() / sizeof(T));
    if (!all.empty()) std::memcpy(static_cast<void*>(all.data()), bytes.data(), bytes.size());
    return all;
  }

  /// Ends every rank of the job (a failure on one rank that the others cannot learn of).
  [[noreturn]] void abort(int code) const;

  /// Wall time spent in the operations above so far [s]: the transfers, and waiting for the
  /// ranks that are behind (load imbalance, a core shared with another job).
  double wait_seconds() const { return wait_seconds_; }

 private:
  explicit Ranks(bool world);
  int rank_ = 0, size_ = 1;
  mutable double wait_seconds_ = 0;
};

/// Runs `f` on every rank. On several ranks an exception on any of them is raised on all of
/// them with the message of the lowest such rank, so that none is left waiting in the next
/// collective call: as an OutputError if that rank's was one (a write failed: exit status 4),
/// else as an InputError. Collective.
void on_every_rank(const Ranks& ranks, const std::function<void()>& f);

}  // namespace ringfrag::sph
