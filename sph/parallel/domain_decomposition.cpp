#include "sph/parallel/domain_decomposition.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <type_traits>

#include "sph/parallel/rcb_partition.hpp"

namespace ringfrag::sph {
namespace {

using Clock = std::chrono::steady_clock;

template <class T>
void put(std::vector<char>& out, const T& value) {
  const char* bytes = reinterpret_cast<const char*>(&value);
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

template <class T>
void take(const char*& in, T& value) {
  std::memcpy(static_cast<void*>(&value), in, sizeof(T));
  in += sizeof(T);
}

/// The fields of a remote ghost sent by its owner. `kinematics` and `state`: what has changed
/// since the last refresh of what the neighbour selection and the pair loops read of a neighbour
/// (mass, material, id are fixed). The bonds' fields only in a scene with bonds
/// (Particles::ghosts_carry_bonds; without, the ghosts do not have them). `everything`: the
/// record a ghost is made from, both of the former and the fixed fields a neighbour is read for.
/// A ghost has no rates, pressure (it carries the stress), velocity gradient (unless a material
/// reconstructs its viscosity), constitutive history or surface normal
/// (Particles::for_each_own_field), and its surface area and ghost
/// source are not sent. Of the 828 bytes of a particle's full record (migration) the rings'
/// ghost records have 327.
template <int dim, class F>
void for_each_sent_field(Particles<dim>& p, GhostUpdate changed, F&& f) {
  const bool bonds = p.ghosts_carry_bonds;
  if (changed != GhostUpdate::state) f(p.position), f(p.velocity), f(p.active);
  if (changed != GhostUpdate::kinematics) {
    f(p.density), f(p.smoothing_length), f(p.sound_speed), f(p.stress), f(p.artificial_stress);
    if (bonds) f(p.bond_reach), f(p.bonded), f(p.deformation_gradient), f(p.bond_stress);
    f(p.kernel_correction);
    if (p.ghosts_carry_velocity_gradient) f(p.velocity_gradient);
  }
  if (changed == GhostUpdate::everything) {
    f(p.mass), f(p.material), f(p.role), f(p.id), f(p.fixed), f(p.reference_volume);
    f(p.reference_smoothing_length);
    if (bonds) f(p.initial_position);
  }
}

/// Appends the full record of particle i (every field) to `out`.
template <int dim>
void pack_record(Particles<dim>& p, std::size_t i, std::vector<char>& out) {
  p.for_each_field([&](auto& field) { put(out, field[i]); });
}

template <int dim>
void unpack_record(Particles<dim>& p, std::size_t i, const char*& in) {
  p.for_each_field([&](auto& field) { take(in, field[i]); });
}

template <int dim>
std::size_t record_bytes(Particles<dim>& p) {
  std::size_t bytes = 0;
  p.for_each_field([&](auto& field) {
    bytes += sizeof(typename std::remove_reference_t<decltype(field)>::value_type);
  });
  return bytes;
}

template <int dim>
std::size_t ghost_update_bytes(Particles<dim>& p, GhostUpdate changed) {
  std::size_t bytes = 0;
  for_each_sent_field(p, changed, [&](auto& field) {
    bytes += sizeof(typename std::remove_reference_t<decltype(field)>::value_type);
  });
  return bytes;
}

template <int dim>
std::vector<double> coordinates_of(const Particles<dim>& p, const std::vector<std::size_t>& which) {
  std::vector<double> x(which.size() * dim);
  for (std::size_t k = 0; k < which.size(); ++k) {
    for (int d = 0; d < dim; ++d) x[k * dim + d] = p.position[which[k]][d];
  }
  return x;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

template <int dim>
DomainDecomposition<dim>::DomainDecomposition(const Ranks& ranks, double imbalance_limit)
    : ranks_(ranks),
      imbalance_limit_(imbalance_limit),
      partition_(std::make_unique<RcbPartition>(dim)) {}

template <int dim>
DomainDecomposition<dim>::~DomainDecomposition() = default;

template <int dim>
void DomainDecomposition<dim>::partition_first(const std::vector<double>& coordinates,
                                               const std::vector<std::uint64_t>& ids) {
  partition_->partition(coordinates, ids, std::vector<double>(ids.size(), 1.0));
}

template <int dim>
bool DomainDecomposition<dim>::owns(const Vec<dim>& x) const {
  return partition_->owner(x.data()) == ranks_.rank();
}

template <int dim>
void DomainDecomposition<dim>::keep_own_share(Particles<dim>& p) {
  p.remove_ghosts();
  const std::size_t n = p.n_real, size = static_cast<std::size_t>(ranks_.size());
  const std::size_t rank = static_cast<std::size_t>(ranks_.rank());
  // Each rank offers one block of the (identical) initial particles to the first partition.
  std::vector<std::size_t> block;
  for (std::size_t a = rank * n / size; a < (rank + 1) * n / size; ++a) {
    if (p.active[a]) block.push_back(a);
  }
  std::vector<std::uint64_t> ids(block.size());
  for (std::size_t k = 0; k < block.size(); ++k) ids[k] = p.id[block[k]];
  partition_first(coordinates_of(p, block), ids);
  std::vector<std::size_t> mine;
  for (std::size_t a = 0; a < n; ++a) {
    const bool owned =
        p.active[a] ? owns(p.position[a]) : a * size / std::max<std::size_t>(n, 1) == rank;
    if (owned) mine.push_back(a);
  }
  p.permute(mine);
}

template <int dim>
void DomainDecomposition<dim>::redistribute(Particles<dim>& p,
                                            const std::vector<std::vector<double>*>& carried,
                                            const std::vector<double>* cost, double reach) {
  const auto start = Clock::now();
  p.remove_ghosts();
  // 1. Load balance.
  double load[2] = {0, 0};  // this rank's cost, twice: for the max and for the sum
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (p.active[a]) load[0] += cost ? (*cost)[a] : 1.0;
  }
  load[1] = load[0];
  ranks_.max(&load[0], 1);
  ranks_.sum(&load[1], 1);
  const double mean = load[1] / ranks_.size();
  profile_.last_imbalance = mean > 0 ? load[0] / mean : 1.0;
  if (profile_.last_imbalance > imbalance_limit_) {
    std::vector<std::size_t> active;
    for (std::size_t a = 0; a < p.n_real; ++a) {
      if (p.active[a]) active.push_back(a);
    }
    std::vector<std::uint64_t> ids(active.size());
    std::vector<double> weights(active.size());
    for (std::size_t k = 0; k < active.size(); ++k) {
      ids[k] = p.id[active[k]];
      weights[k] = cost ? (*cost)[active[k]] : 1.0;
    }
    partition_->partition(coordinates_of(p, active), ids, weights);
    ++profile_.repartitions;
  }
  // 2. and 3.
  migrate(p, carried);
  make_remote_ghosts(p, reach);
  fresh_ = true;
  ++profile_.redistributions;
  profile_.seconds += seconds_since(start);
}

template <int dim>
void DomainDecomposition<dim>::migrate(Particles<dim>& p,
                                       const std::vector<std::vector<double>*>& carried) {
  const int size = ranks_.size(), rank = ranks_.rank();
  send_buffers_.assign(size, {});
  std::vector<std::size_t> kept;
  kept.reserve(p.n_real);
  for (std::size_t a = 0; a < p.n_real; ++a) {
    const double* x = p.position[a].data();
    const int owner =
        !p.active[a] || partition_->inside_own_region(x, x) ? rank : partition_->owner(x);
    if (owner == rank) {
      kept.push_back(a);
      continue;
    }
    pack_record(p, a, send_buffers_[owner]);
    for (const std::vector<double>* values : carried) put(send_buffers_[owner], (*values)[a]);
    ++profile_.migrated;
  }
  for (int r = 0; r < size; ++r)
    profile_.bytes_sent += static_cast<double>(send_buffers_[r].size());
  ranks_.exchange(send_buffers_, receive_buffers_, false);
  const std::size_t bytes = record_bytes(p) + carried.size() * sizeof(double);
  std::size_t arriving = 0;
  for (int r = 0; r < size; ++r) {
    if (r != rank) arriving += receive_buffers_[r].size() / bytes;
  }
  // Kept particles first (their order unchanged), then the arrivals by sending rank.
  for (std::vector<double>* values : carried) {
    std::vector<double> moved(kept.size() + arriving);
    for (std::size_t k = 0; k < kept.size(); ++k) moved[k] = (*values)[kept[k]];
    *values = std::move(moved);
  }
  p.permute(kept);
  std::size_t slot = p.n_real;
  p.resize(slot + arriving);
  for (int r = 0; r < size; ++r) {
    if (r == rank) continue;
    const char* in = receive_buffers_[r].data();
    for (std::size_t k = 0; k < receive_buffers_[r].size() / bytes; ++k, ++slot) {
      unpack_record(p, slot, in);
      for (std::vector<double>* values : carried) take(in, (*values)[slot]);
    }
  }
  p.n_real = slot;
  release_buffers();
}

template <int dim>
void DomainDecomposition<dim>::make_remote_ghosts(Particles<dim>& p, double reach) {
  const int size = ranks_.size(), rank = ranks_.rank();
  ghost_sends_.assign(size, {});
  std::vector<int> overlapping;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (!p.active[a]) continue;
    const double halo = p.search_radius(a) + reach;
    Vec<dim> lower = p.position[a].array() - halo, upper = p.position[a].array() + halo;
    if (partition_->inside_own_region(lower.data(), upper.data())) continue;
    partition_->ranks_overlapping(lower.data(), upper.data(), overlapping);
    for (int r : overlapping) {
      if (r != rank) ghost_sends_[r].push_back(static_cast<std::uint32_t>(a));
    }
  }
  const std::size_t bytes = ghost_update_bytes(p, GhostUpdate::everything);
  const auto pack = [&](std::size_t a, std::vector<char>& out) {
    for_each_sent_field(p, GhostUpdate::everything, [&](auto& field) { put(out, field[a]); });
  };
  send_buffers_.assign(size, {});
  for (int r = 0; r < size; ++r) {
    send_buffers_[r].reserve(ghost_sends_[r].size() * bytes);
    for (std::uint32_t a : ghost_sends_[r]) pack(a, send_buffers_[r]);
    profile_.bytes_sent += static_cast<double>(send_buffers_[r].size());
  }
  ranks_.exchange(send_buffers_, receive_buffers_, false);
  std::vector<std::vector<char>>().swap(send_buffers_);  // before the ghosts' slots are added
  ghost_first_.assign(size, 0);
  ghost_count_.assign(size, 0);
  std::size_t slot = p.n_real;
  for (int r = 0; r < size; ++r) {
    if (r != rank) ghost_count_[r] = receive_buffers_[r].size() / bytes;
  }
  remote_count_ = 0;
  for (int r = 0; r < size; ++r) remote_count_ += ghost_count_[r];
  profile_.remote_ghosts = static_cast<double>(remote_count_);
  p.add_ghost_slots(remote_count_);
  for (int r = 0; r < size; ++r) {
    ghost_first_[r] = slot;
    const char* in = receive_buffers_[r].data();
    for (std::size_t k = 0; k < ghost_count_[r]; ++k, ++slot) {
      for_each_sent_field(p, GhostUpdate::everything, [&](auto& field) { take(in, field[slot]); });
      p.ghost_source[slot] = -1;  // a copy of another rank's particle: no local source
    }
    std::vector<char>().swap(receive_buffers_[r]);
  }
  release_buffers();
}

template <int dim>
void DomainDecomposition<dim>::release_buffers() {
  // The records of the last migration or ghost exchange: not kept until the next one.
  std::vector<std::vector<char>>().swap(send_buffers_);
  std::vector<std::vector<char>>().swap(receive_buffers_);
}

template <int dim>
template <class Pack, class Unpack>
double DomainDecomposition<dim>::send_to_remote_ghosts(
    std::size_t bytes, Pack&& pack, Unpack&& unpack, std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& received) const {
  const int size = ranks_.size(), rank = ranks_.rank();
  send.assign(size, {});
  received.resize(size);
  double sent = 0;
  for (int r = 0; r < size; ++r) {
    send[r].reserve(ghost_sends_[r].size() * bytes);
    for (std::uint32_t a : ghost_sends_[r]) pack(a, send[r]);
    sent += static_cast<double>(send[r].size());
    received[r].resize(r == rank ? 0 : ghost_count_[r] * bytes);
  }
  ranks_.exchange(send, received, true);
  for (int r = 0; r < size; ++r) {
    if (r == rank) continue;
    const char* in = received[r].data();
    for (std::size_t k = 0; k < ghost_count_[r]; ++k) unpack(ghost_first_[r] + k, in);
  }
  return sent;
}

template <int dim>
void DomainDecomposition<dim>::refresh(Particles<dim>& p, GhostUpdate changed) {
  if (fresh_) {
    fresh_ = false;
    return;
  }
  const auto start = Clock::now();
  profile_.bytes_sent += send_to_remote_ghosts(
      ghost_update_bytes(p, changed),
      [&](std::size_t a, std::vector<char>& out) {
        for_each_sent_field(p, changed, [&](auto& field) { put(out, field[a]); });
      },
      [&](std::size_t g, const char*& in) {
        for_each_sent_field(p, changed, [&](auto& field) { take(in, field[g]); });
      },
      send_buffers_, receive_buffers_);
  ++profile_.refreshes;
  profile_.seconds += seconds_since(start);
}

template <int dim>
template <class T>
void DomainDecomposition<dim>::copy_values_to_remote_ghosts(std::vector<T>& values) const {
  std::vector<std::vector<char>> send, received;
  send_to_remote_ghosts(
      sizeof(T), [&](std::size_t a, std::vector<char>& out) { put(out, values[a]); },
      [&](std::size_t g, const char*& in) { take(in, values[g]); }, send, received);
}

template <int dim>
void DomainDecomposition<dim>::copy_to_remote_ghosts(std::vector<std::uint64_t>& values) const {
  copy_values_to_remote_ghosts(values);
}

template class DomainDecomposition<1>;
template class DomainDecomposition<2>;
template class DomainDecomposition<3>;

}  // namespace ringfrag::sph
