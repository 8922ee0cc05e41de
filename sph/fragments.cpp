#include "sph/fragments.hpp"

#include <algorithm>
#include <numeric>

#include "sph/total_lagrangian.hpp"

namespace ringfrag::sph {
namespace {

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];  // path halving
    i = parent[i];
  }
  return i;
}

template <int dim>
bool intact_ring(const Particles<dim>& p, std::size_t i) {
  return p.active[i] && p.role[i] == Role::ring && !p.history[i].failed;
}

}  // namespace

template <int dim>
FragmentList<dim> find_fragments(const Particles<dim>& p, const NeighbourSearch<dim>& search,
                                 std::size_t min_particles, const CrackSurface<dim>* cracks) {
  const std::size_t n = p.n_real;
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < n; ++a) {
    if (!intact_ring(p, a)) continue;
    for (std::size_t k = search.begin(a); k < search.end(a); ++k) {
      std::size_t b = search[k];
      const double support = p.smoothing_length[a] + p.smoothing_length[b];  // 2 h_ab
      if (b >= n) b = static_cast<std::size_t>(p.ghost_source[b]);           // periodic image
      if (!intact_ring(p, b)) continue;
      // Bonded particles hold together by their bonds, the others within the kernel support
      // (the lists reach further for a particle with stretched bonds).
      const bool linked = p.bonded[a] && p.bonded[b] ? bonded_pair(p, a, b, cracks)
                                                     : search.distance2(k) < support * support;
      if (!linked) continue;
      const std::size_t ra = find_root(parent, a), rb = find_root(parent, b);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  FragmentList<dim> out;
  out.fragment_of.assign(n, -1);
  std::vector<int> slot(n, -1);
  std::vector<Fragment<dim>> groups;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t a = 0; a < n; ++a) {
    if (p.role[a] != Role::ring) continue;
    out.ring_mass += p.mass[a];
    if (!intact_ring(p, a)) {
      out.dust_mass += p.mass[a];
      continue;
    }
    const std::size_t root = find_root(parent, a);
    if (slot[root] < 0) {
      slot[root] = static_cast<int>(groups.size());
      groups.emplace_back();
      groups.back().smallest_id = p.id[a];
      members.emplace_back();
    }
    Fragment<dim>& f = groups[slot[root]];
    f.mass += p.mass[a];
    ++f.particles;
    f.centre += p.mass[a] * p.position[a];
    f.velocity += p.mass[a] * p.velocity[a];
    f.smallest_id = std::min(f.smallest_id, p.id[a]);
    members[slot[root]].push_back(a);
  }
  std::vector<std::size_t> order(groups.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    if (groups[i].mass != groups[j].mass) return groups[i].mass > groups[j].mass;
    return groups[i].smallest_id < groups[j].smallest_id;
  });
  for (std::size_t i : order) {
    Fragment<dim> f = groups[i];
    if (f.particles < min_particles) {
      out.dust_mass += f.mass;
      continue;
    }
    f.centre /= f.mass;
    f.velocity /= f.mass;
    for (std::size_t a : members[i]) out.fragment_of[a] = static_cast<int>(out.fragments.size());
    out.fragments.push_back(f);
  }
  return out;
}

template FragmentList<1> find_fragments(const Particles<1>&, const NeighbourSearch<1>&, std::size_t,
                                        const CrackSurface<1>*);
template FragmentList<2> find_fragments(const Particles<2>&, const NeighbourSearch<2>&, std::size_t,
                                        const CrackSurface<2>*);
template FragmentList<3> find_fragments(const Particles<3>&, const NeighbourSearch<3>&, std::size_t,
                                        const CrackSurface<3>*);

}  // namespace ringfrag::sph
