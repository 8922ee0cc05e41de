#include "sph/parallel/distributed_fragments.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace ringfrag::sph {
namespace {

template <int dim>
struct RingRecord {
  double position[dim], velocity[dim], initial_position[dim];
  double mass, smoothing_length, reference_smoothing_length, bond_reach;
  std::uint64_t id;
  int material;
  std::uint8_t active, failed, bonded;
};

}  // namespace

template <int dim>
FragmentList<dim> find_fragments_across_ranks(const Particles<dim>& p, const Ranks& ranks,
                                              std::size_t min_particles,
                                              const CrackSurface<dim>* cracks) {
  using Record = RingRecord<dim>;
  std::vector<std::size_t> ring;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (p.role[a] == Role::ring) ring.push_back(a);
  }
  std::vector<char> local(ring.size() * sizeof(Record));
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const std::size_t a = ring[k];
    Record r{};
    for (int d = 0; d < dim; ++d) {
      r.position[d] = p.position[a][d];
      r.velocity[d] = p.velocity[a][d];
      r.initial_position[d] = p.initial_position[a][d];
    }
    r.mass = p.mass[a];
    r.smoothing_length = p.smoothing_length[a];
    r.reference_smoothing_length = p.reference_smoothing_length[a];
    r.bond_reach = p.bond_reach[a];
    r.material = p.material[a];
    r.bonded = p.bonded[a];
    r.id = p.id[a];
    r.active = p.active[a];
    r.failed = p.history[a].failed ? 1 : 0;
    std::memcpy(local.data() + k * sizeof(Record), &r, sizeof(Record));
  }
  std::vector<int> sizes;
  const std::vector<char> all = ranks.gather(local, sizes);

  FragmentList<dim> out;
  std::vector<char> fragment_bytes;  // rank 0: fragment index per gathered record, as int
  std::vector<int> fragment_sizes;
  if (ranks.root()) {
    const std::size_t n = all.size() / sizeof(Record);
    std::vector<Record> records(n);
    if (n > 0) std::memcpy(records.data(), all.data(), n * sizeof(Record));
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t i, std::size_t j) { return records[i].id < records[j].id; });
    Particles<dim> q;
    bool any_active = false;
    for (std::size_t i : order) {
      const Record& r = records[i];
      MaterialState state;
      state.failed = r.failed != 0;
      q.add(Eigen::Map<const Vec<dim>>(r.position), Eigen::Map<const Vec<dim>>(r.velocity), r.mass,
            1.0, 0.0, r.smoothing_length, r.material, Role::ring, r.id, state);
      q.active.back() = r.active;
      q.initial_position.back() = Eigen::Map<const Vec<dim>>(r.initial_position);
      q.reference_smoothing_length.back() = r.reference_smoothing_length;
      q.bond_reach.back() = r.bond_reach;
      q.bonded.back() = r.bonded;
      any_active = any_active || r.active;
    }
    NeighbourSearch<dim> search;
    if (any_active) {
      search.build(q, 0.0);
      out = find_fragments(q, search, min_particles, cracks);
    } else {  // no active ring particle: everything is dust
      for (std::size_t k = 0; k < n; ++k) out.ring_mass += q.mass[k];
      out.dust_mass = out.ring_mass;
      out.fragment_of.assign(n, -1);
    }
    std::vector<int> fragment_gathered(n, -1);
    for (std::size_t k = 0; k < n; ++k) fragment_gathered[order[k]] = out.fragment_of[k];
    fragment_bytes.resize(n * sizeof(int));
    if (n > 0) std::memcpy(fragment_bytes.data(), fragment_gathered.data(), n * sizeof(int));
    for (int s : sizes)
      fragment_sizes.push_back(static_cast<int>(s / sizeof(Record) * sizeof(int)));
  }
  const std::vector<char> mine =
      ranks.scatter(fragment_bytes, fragment_sizes, static_cast<int>(ring.size() * sizeof(int)));
  out.fragment_of.assign(p.n_real, -1);
  for (std::size_t k = 0; k < ring.size(); ++k) {
    std::memcpy(&out.fragment_of[ring[k]], mine.data() + k * sizeof(int), sizeof(int));
  }
  return out;
}

template FragmentList<1> find_fragments_across_ranks(const Particles<1>&, const Ranks&, std::size_t,
                                                     const CrackSurface<1>*);
template FragmentList<2> find_fragments_across_ranks(const Particles<2>&, const Ranks&, std::size_t,
                                                     const CrackSurface<2>*);
template FragmentList<3> find_fragments_across_ranks(const Particles<3>&, const Ranks&, std::size_t,
                                                     const CrackSurface<3>*);

}  // namespace ringfrag::sph
