// Domain decomposition of the SPH particles over MPI ranks (docs/sph.md, "Distributed runs").
//
// Each rank owns the particles in its region of a recursive coordinate bisection (Zoltan RCB,
// sph/parallel/rcb_partition.hpp); they are its real particles [0, n_real). At every rebuild of
// the neighbour candidates (Simulation::rebuild_neighbours, ghosts removed):
//   1. load balance: if the largest rank cost exceeds the mean by more than the imbalance limit
//      (cost = 1 + candidate count per particle), the cuts are recomputed from the current
//      positions with the cost as weights, seeded by the previous cuts;
//   2. migration: active particles outside this rank's region go to the rank owning their
//      position, as full particle records (every field of Particles, MaterialState included,
//      plus the Simulation's per-particle values passed as `carried`);
//   3. remote ghosts: every active particle b whose box x_b +- (r_b + reach) meets another rank's
//      region (r_b its search radius, max(h_b, bond reach)) is
//      copied to that rank (the fields a neighbour is read for, not the full record), where it is
//      appended after the real particles, at [n_real, n_real + remote_ghosts()), before the
//      boundary ghosts (walls), which the Simulation then makes from the real and the remote
//      particles alike.
// Between rebuilds refresh() (called where the Simulation refreshes its boundary ghosts:
// after the drift, and after the material update) sends the owners' current kinematics, or
// state, to the same remote ghosts. The reach is r_max + skin (r_max the largest search radius
// over the ranks): a candidate pair is closer than r_a + r_b + skin <= r_max + r_b + skin at the
// build, when every real particle is inside its rank's region, and the candidate lists (hence
// the ghosts needed) stay fixed until the next build.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sph/parallel/ghost_update.hpp"
#include "sph/parallel/ranks.hpp"
#include "sph/particles.hpp"

namespace ringfrag {
class Archive;
}

namespace ringfrag::sph {

class RcbPartition;

/// Time and bytes of the exchanges between ranks (the communication share of the benchmark).
struct ExchangeProfile {
  double seconds = 0;     ///< wall time in redistribute() and refresh(), packing included [s]
  double bytes_sent = 0;  ///< particle records and ghost updates sent by this rank [bytes]
  long redistributions = 0;
  long refreshes = 0;
  long repartitions = 0;      ///< RCB recomputed for load balance (the first partition excluded)
  long migrated = 0;          ///< particles sent to another owner
  double last_imbalance = 1;  ///< largest rank cost / mean rank cost at the last rebuild
  double remote_ghosts = 0;   ///< other ranks' particles held here after the last rebuild
};

template <int dim>
class DomainDecomposition {
 public:
  /// Repartitions when the largest rank cost exceeds the mean cost by `imbalance_limit` (>= 1,
  /// checked at each rebuild; docs/sph.md gives the reason for the default).
  DomainDecomposition(const Ranks& ranks, double imbalance_limit);
  ~DomainDecomposition();

  /// Every rank built the whole initial scene: keeps this rank's share of it (the first RCB
  /// partition, unit weights). Call before the Simulation is constructed.
  void keep_own_share(Particles<dim>& p);
  /// The first RCB partition (unit weights) of the points every rank offers (`coordinates`: dim
  /// per point, with their global ids); together the ranks' offers are the scene's particles.
  void partition_first(const std::vector<double>& coordinates,
                       const std::vector<std::uint64_t>& ids);
  /// Whether a particle at x belongs to this rank's region.
  bool owns(const Vec<dim>& x) const;

  /// Steps 1-3 above. `p` holds no ghosts; `carried` are per-real-particle arrays that move
  /// with their particles; cost is one of them (or null: unit weights); `reach` [m] as above.
  void redistribute(Particles<dim>& p, const std::vector<std::vector<double>*>& carried,
                    const std::vector<double>* cost, double reach);
  /// The remote ghosts' fields that `changed`, from their owners (after redistribute, the first
  /// call is a no-op: the records are fresh).
  void refresh(Particles<dim>& p, GhostUpdate changed);

  /// Copies `values` of the real particles (one per particle slot, ghosts included) to this
  /// rank's copies of other ranks' particles, from their owners; the lists are those of the last
  /// redistribute. Collective. (Values the ghost refresh does not carry: fragment labels.)
  void copy_to_remote_ghosts(std::vector<std::uint64_t>& values) const;

  std::size_t remote_ghosts() const { return remote_count_; }
  const Ranks& ranks() const { return ranks_; }
  const ExchangeProfile& profile() const { return profile_; }

  /// Saves or restores what the next refresh, migration and repartition read: the RCB cuts,
  /// the remote-ghost lists (which local particles go to which rank, where each rank's copies
  /// are here) and the profile (sph/checkpoint.cpp).
  void transfer(Archive& archive);

 private:
  void migrate(Particles<dim>& p, const std::vector<std::vector<double>*>& carried);
  void make_remote_ghosts(Particles<dim>& p, double reach);
  void release_buffers();
  template <class T>
  void copy_values_to_remote_ghosts(std::vector<T>& values) const;
  /// Sends `bytes` per remote ghost along the lists of the last redistribute: pack(a, out) for
  /// each local particle a another rank holds a copy of, unpack(g, in) for each copy g here.
  /// Returns the bytes this rank sent.
  template <class Pack, class Unpack>
  double send_to_remote_ghosts(std::size_t bytes, Pack&& pack, Unpack&& unpack,
                               std::vector<std::vector<char>>& send,
                               std::vector<std::vector<char>>& received) const;

  const Ranks& ranks_;
  double imbalance_limit_;
  std::unique_ptr<RcbPartition> partition_;
  std::vector<std::vector<std::uint32_t>> ghost_sends_;  ///< per rank: local indices sent
  std::vector<std::vector<char>> send_buffers_, receive_buffers_;
  std::vector<std::size_t> ghost_first_;  ///< per rank: first slot of its remote ghosts here
  std::vector<std::size_t> ghost_count_;  ///< per rank: number of its remote ghosts here
  std::size_t remote_count_ = 0;
  bool fresh_ = false;
  ExchangeProfile profile_;
};

}  // namespace ringfrag::sph
