#include "sph/parallel/ranks.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include "shared_materials/parameters.hpp"

namespace ringfrag::sph {
namespace {

int checked_count(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::runtime_error("MPI exchange of " + std::to_string(bytes) +
                             " bytes exceeds MPI's int count (use more ranks)");
  }
  return static_cast<int>(bytes);
}

/// Adds the time from construction to destruction to `total` (the time spent in MPI calls that
/// wait for the other ranks: transfers, and the other ranks' being behind).
class Waiting {
 public:
  explicit Waiting(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Waiting() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

/// A value and its tag, reduced to the smallest value and, among equal values, the smallest tag.
struct TaggedValue {
  double value;
  std::uint64_t tag;
};

void min_tagged(void* in, void* inout, int* count, MPI_Datatype*) {
  const TaggedValue* a = static_cast<const TaggedValue*>(in);
  TaggedValue* b = static_cast<TaggedValue*>(inout);
  for (int i = 0; i < *count; ++i) {
    if (a[i].value < b[i].value || (a[i].value == b[i].value && a[i].tag < b[i].tag)) b[i] = a[i];
  }
}

}  // namespace

Ranks::Ranks(bool world) {
  if (!world) return;
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  if (initialised && !finalised) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
}

const Ranks& Ranks::world() {
  static const Ranks ranks(true);
  return ranks;
}

const Ranks& Ranks::single() {
  static const Ranks ranks(false);
  return ranks;
}

void Ranks::sum(double* values, int count) const {
  Waiting waiting(wait_seconds_);
  if (distributed())
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}
void Ranks::max(double* values, int count) const {
  Waiting waiting(wait_seconds_);
  if (distributed())
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}
void Ranks::min(double* values, int count) const {
  Waiting waiting(wait_seconds_);
  if (distributed())
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
}
double Ranks::sum(double value) const {
  sum(&value, 1);
  return value;
}
double Ranks::max(double value) const {
  max(&value, 1);
  return value;
}
double Ranks::min(double value) const {
  min(&value, 1);
  return value;
}
std::uint64_t Ranks::sum(std::uint64_t value) const {
  sum(&value, 1);
  return value;
}
void Ranks::sum(std::uint64_t* values, int count) const {
  Waiting waiting(wait_seconds_);
  if (distributed()) {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  }
}
std::uint64_t Ranks::max(std::uint64_t value) const {
  Waiting waiting(wait_seconds_);
  if (distributed()) {
    MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
  }
  return value;
}
bool Ranks::any(bool value) const {
  Waiting waiting(wait_seconds_);
  int flag = value ? 1 : 0;
  if (distributed()) MPI_Allreduce(MPI_IN_PLACE, &flag, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return flag != 0;
}
std::uint64_t Ranks::exclusive_prefix_sum(std::uint64_t value) const {
  Waiting waiting(wait_seconds_);
  std::uint64_t below = 0;
  if (distributed()) {
    MPI_Exscan(&value, &below, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    if (rank_ == 0) below = 0;  // MPI_Exscan leaves rank 0's result undefined
  }
  return below;
}

void Ranks::min_with_tag(double& value, std::uint64_t& tag) const {
  Waiting waiting(wait_seconds_);
  if (!distributed()) return;
  // One reduction (it runs every step): a 16-byte type and a commutative operation, made once.
  static MPI_Datatype type = [] {
    MPI_Datatype t;
    MPI_Type_contiguous(sizeof(TaggedValue), MPI_BYTE, &t);
    MPI_Type_commit(&t);
    return t;
  }();
  static MPI_Op operation = [] {
    MPI_Op op;
    MPI_Op_create(min_tagged, 1, &op);
    return op;
  }();
  TaggedValue v{value, tag};
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, type, operation, MPI_COMM_WORLD);
  value = v.value;
  tag = v.tag;
}

void Ranks::exchange(const std::vector<std::vector<char>>& send,
                     std::vector<std::vector<char>>& received, bool sizes_known) const {
  Waiting waiting(wait_seconds_);  // packing is the caller's: this is transfer and waiting
  if (!sizes_known) {
    std::vector<long long> out(size_), in(size_);
    for (int r = 0; r < size_; ++r) out[r] = static_cast<long long>(send[r].size());
    if (distributed()) {
      MPI_Alltoall(out.data(), 1, MPI_LONG_LONG, in.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD);
    } else {
      in = out;
    }
    received.resize(size_);
    for (int r = 0; r < size_; ++r) received[r].resize(static_cast<std::size_t>(in[r]));
  }
  if (!distributed()) {
    received[0] = send[0];
    return;
  }
  std::vector<MPI_Request> requests;
  requests.reserve(2 * size_);
  for (int r = 0; r < size_; ++r) {
    if (r == rank_ || received[r].empty()) continue;
    requests.emplace_back();
    MPI_Irecv(received[r].data(), checked_count(received[r].size()), MPI_BYTE, r, 17,
              MPI_COMM_WORLD, &requests.back());
  }
  for (int r = 0; r < size_; ++r) {
    if (r == rank_ || send[r].empty()) continue;
    requests.emplace_back();
    MPI_Isend(send[r].data(), checked_count(send[r].size()), MPI_BYTE, r, 17, MPI_COMM_WORLD,
              &requests.back());
  }
  received[rank_] = send[rank_];
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

std::vector<char> Ranks::gather(const std::vector<char>& local, std::vector<int>& sizes) const {
  Waiting waiting(wait_seconds_);
  const int mine = checked_count(local.size());
  if (!distributed()) {
    sizes = {mine};
    return local;
  }
  sizes.assign(root() ? size_ : 0, 0);
  MPI_Gather(&mine, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(sizes.size(), 0);
  std::size_t total = 0;
  for (std::size_t r = 0; r < sizes.size(); ++r) {
    offsets[r] = checked_count(total);
    total += static_cast<std::size_t>(sizes[r]);
  }
  std::vector<char> all(total);
  MPI_Gatherv(local.data(), mine, MPI_BYTE, all.data(), sizes.data(), offsets.data(), MPI_BYTE, 0,
              MPI_COMM_WORLD);
  return all;
}

std::vector<std::uint64_t> Ranks::all_gather(const std::vector<std::uint64_t>& local) const {
  Waiting waiting(wait_seconds_);
  if (!distributed()) return local;
  std::vector<std::uint64_t> all(local.size() * static_cast<std::size_t>(size_));
  MPI_Allgather(local.data(), checked_count(local.size()), MPI_UINT64_T, all.data(),
                checked_count(local.size()), MPI_UINT64_T, MPI_COMM_WORLD);
  return all;
}

void Ranks::broadcast(std::vector<char>& bytes) const {
  Waiting waiting(wait_seconds_);
  if (!distributed()) return;
  long long n = static_cast<long long>(bytes.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  bytes.resize(static_cast<std::size_t>(n));
  MPI_Bcast(bytes.data(), checked_count(bytes.size()), MPI_BYTE, 0, MPI_COMM_WORLD);
}

void Ranks::abort(int code) const {
  if (distributed()) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

void on_every_rank(const Ranks& ranks, const std::function<void()>& f) {
  if (!ranks.distributed()) {
    f();
    return;
  }
  // The message, after a first character saying the kind: 'O' an OutputError, 'I' any other.
  std::string error;
  try {
    f();
  } catch (const OutputError& e) {
    error = std::string("O") + (*e.what() ? e.what() : "failed (no message)");
  } catch (const std::exception& e) {
    error = std::string("I") + (*e.what() ? e.what() : "failed (no message)");
  }
  if (!ranks.any(!error.empty())) return;
  std::vector<int> sizes;
  const std::vector<char> all = ranks.gather(std::vector<char>(error.begin(), error.end()), sizes);
  std::vector<char> first;
  std::size_t offset = 0;
  for (int size : sizes) {  // rank 0 only: the first rank's message
    if (size > 0) {
      first.assign(all.begin() + offset, all.begin() + offset + size);
      break;
    }
    offset += static_cast<std::size_t>(size);
  }
  ranks.broadcast(first);
  const std::string message(first.begin() + 1, first.end());
  if (first.front() == 'O') throw OutputError(message);
  throw InputError(message);
}

}  // namespace ringfrag::sph
