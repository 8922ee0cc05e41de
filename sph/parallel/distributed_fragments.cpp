#include "sph/parallel/distributed_fragments.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "sph/total_lagrangian.hpp"

namespace ringfrag::sph {
namespace {

constexpr std::uint64_t kNoFragment = ~std::uint64_t{0};  ///< label of a particle in none

template <int dim>
bool intact_ring(const Particles<dim>& p, std::size_t i) {
  return p.active[i] && p.role[i] == Role::ring && !p.history[i].failed;
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];  // path halving
    i = parent[i];
  }
  return i;
}

/// Where the slots of `p` come from: [0, real) this rank's, [real, boundary) other ranks'
/// copies, [boundary, size) boundary ghosts (images of one of the former).
struct Slots {
  std::size_t real = 0, boundary = 0;
};

/// The components of the intact ring particles of this rank, joined by their links among
/// themselves, and the links that reach another rank's copy.
struct Components {
  std::vector<std::size_t> parent;                            ///< union-find of the real ones
  std::vector<std::uint64_t> smallest;                        ///< per root: smallest label
  std::vector<std::pair<std::size_t, std::size_t>> crossing;  ///< (real a, copy g), linked
  std::vector<std::uint64_t> label;  ///< per slot up to `boundary`: its component's smallest id
};

/// sph/fragments.hpp's link between real particle a and slot b: bonded particles by their
/// bond, the others within the kernel support at the current positions and h. A boundary ghost
/// is its source's image: the distance is to the image, the bond and the identity the source's.
template <int dim>
bool linked(const Particles<dim>& p, std::size_t a, std::size_t b, std::size_t source,
            const CrackSurface<dim>* cracks) {
  if (p.bonded[a] && p.bonded[source]) return bonded_pair(p, a, source, cracks);
  const double support = p.smoothing_length[a] + p.smoothing_length[b];  // 2 h_ab
  return (p.position[a] - p.position[b]).squaredNorm() < support * support;
}

template <int dim>
Components join_own(const Particles<dim>& p, const NeighbourSearch<dim>& search, Slots slots,
                    const CrackSurface<dim>* cracks) {
  Components c;
  c.parent.resize(slots.real);
  std::iota(c.parent.begin(), c.parent.end(), 0);
  for (std::size_t a = 0; a < slots.real; ++a) {
    if (!intact_ring(p, a)) continue;
    const std::uint32_t* candidate = search.candidates_of(a);
    for (std::size_t k = 0; k < search.candidate_count(a); ++k) {
      const std::size_t b = candidate[k];
      const long s = b < slots.boundary ? static_cast<long>(b) : p.ghost_source[b];
      if (s < 0) continue;
      const std::size_t source = static_cast<std::size_t>(s);
      if (source < slots.real && !intact_ring(p, source)) continue;  // a copy: its label says
      if (!linked(p, a, b, source, cracks)) continue;
      if (source >= slots.real) {
        c.crossing.emplace_back(a, source);
        continue;
      }
      const std::size_t ra = find_root(c.parent, a), rb = find_root(c.parent, source);
      if (ra != rb) c.parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  c.smallest.assign(slots.real, kNoFragment);
  for (std::size_t a = 0; a < slots.real; ++a) {
    if (!intact_ring(p, a)) continue;
    std::uint64_t& s = c.smallest[find_root(c.parent, a)];
    s = std::min(s, p.id[a]);
  }
  return c;
}

/// Labels the real particles by their components' smallest known id and copies them to the
/// other ranks' copies of them.
template <int dim>
void share_labels(const Particles<dim>& p, Components& c, Slots slots,
                  const DomainDecomposition<dim>* decomposition) {
  c.label.assign(slots.boundary, kNoFragment);
  for (std::size_t a = 0; a < slots.real; ++a) {
    if (intact_ring(p, a)) c.label[a] = c.smallest[find_root(c.parent, a)];
  }
  if (decomposition) decomposition->copy_to_remote_ghosts(c.label);
}

/// Lowers every component's label to the smallest reachable through the ranks' copies; a copy
/// of a particle in no fragment carries kNoFragment, which lowers nothing.
template <int dim>
void join_across_ranks(const Particles<dim>& p, Components& c, Slots slots,
                       const DomainDecomposition<dim>* decomposition, const Ranks& ranks) {
  share_labels(p, c, slots, decomposition);
  for (;;) {
    bool fell = false;
    for (const auto& [a, g] : c.crossing) {
      std::uint64_t& s = c.smallest[find_root(c.parent, a)];
      if (c.label[g] < s) s = c.label[g], fell = true;
    }
    if (!ranks.any(fell)) return;
    share_labels(p, c, slots, decomposition);
  }
}

/// Exact sums of positive masses: each mass times 2^scale is an integer (or truncated to one
/// beyond a mass range of 2^38), added in 128 bits, so that no order of addition changes them.
struct ExactMass {
  int scale = 0;
  unsigned __int128 units = 0;
  void add(double mass) { units += static_cast<unsigned __int128>(std::ldexp(mass, scale)); }
  double value() const { return std::ldexp(static_cast<double>(units), -scale); }
};

/// The power of two that makes every ring mass an integer (52 bits below the smallest one's
/// leading bit) while the largest stays below 2^91 (so 2^36 of them fit in 128 bits).
template <int dim>
int mass_scale(const Particles<dim>& p, const Ranks& ranks) {
  double exponents[2] = {1e300, 1e300};  // the smallest, minus the largest: one reduction
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (p.role[a] != Role::ring || !(p.mass[a] > 0)) continue;
    const double e = std::ilogb(p.mass[a]);
    exponents[0] = std::min(exponents[0], e);
    exponents[1] = std::min(exponents[1], -e);
  }
  ranks.min(exponents, 2);
  const double smallest = exponents[0], largest = -exponents[1];
  if (largest < smallest) return 0;  // no ring
  return static_cast<int>(std::min(52.0 - smallest, 90.0 - largest));
}

/// Sums of the ring's and the dust's masses over the ranks, exactly.
void sum_over_ranks(ExactMass* masses, int count, const Ranks& ranks) {
  std::vector<std::uint64_t> limbs(4 * static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    for (int l = 0; l < 4; ++l)
      limbs[4 * i + l] = static_cast<std::uint32_t>(masses[i].units >> (32 * l));
  }
  ranks.sum(limbs.data(), static_cast<int>(limbs.size()));
  for (int i = 0; i < count; ++i) {
    masses[i].units = 0;
    for (int l = 0; l < 4; ++l)
      masses[i].units += static_cast<unsigned __int128>(limbs[4 * i + l]) << (32 * l);
  }
}

/// What a fragment's sums need of one member, sent to the rank that sums its component.
template <int dim>
struct Member {
  std::uint64_t label, id;
  double mass;
  double position[dim], velocity[dim];
};

template <class T>
std::vector<T> records_of(const std::vector<char>& bytes) {
  std::vector<T> out(bytes.size() / sizeof(T));
  if (!out.empty())
    std::memcpy(static_cast<void*>(out.data()), bytes.data(), out.size() * sizeof(T));
  return out;
}

template <class T>
void append_record(std::vector<char>& bytes, const T& record) {
  const char* raw = reinterpret_cast<const char*>(&record);
  bytes.insert(bytes.end(), raw, raw + sizeof(T));
}

/// The members of each component, on the rank label mod size, in (label, id) order.
template <int dim>
std::vector<Member<dim>> gather_members(const Particles<dim>& p, const Components& c,
                                        const Ranks& ranks) {
  std::vector<std::vector<char>> send(ranks.size()), received;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (c.label[a] == kNoFragment) continue;
    Member<dim> m{c.label[a], p.id[a], p.mass[a], {}, {}};
    for (int d = 0; d < dim; ++d)
      m.position[d] = p.position[a][d], m.velocity[d] = p.velocity[a][d];
    append_record(send[c.label[a] % static_cast<std::uint64_t>(ranks.size())], m);
  }
  ranks.exchange(send, received, false);
  std::vector<Member<dim>> members;
  for (const std::vector<char>& bytes : received) {
    const std::vector<Member<dim>> from = records_of<Member<dim>>(bytes);
    members.insert(members.end(), from.begin(), from.end());
  }
  std::sort(members.begin(), members.end(), [](const Member<dim>& x, const Member<dim>& y) {
    return x.label != y.label ? x.label < y.label : x.id < y.id;
  });
  return members;
}

/// The components summed over their members in id order (sph/fragments.cpp's order): those of
/// at least `min_particles` as fragments, the others' masses added to `dust`.
template <int dim>
std::vector<Fragment<dim>> sum_components(const std::vector<Member<dim>>& members,
                                          std::size_t min_particles, ExactMass& dust) {
  std::vector<Fragment<dim>> out;
  for (std::size_t i = 0; i < members.size();) {
    Fragment<dim> f;
    f.smallest_id = members[i].label;
    for (; i < members.size() && members[i].label == f.smallest_id; ++i) {
      const Member<dim>& m = members[i];
      f.mass += m.mass;
      ++f.particles;
      f.centre += m.mass * Eigen::Map<const Vec<dim>>(m.position);
      f.velocity += m.mass * Eigen::Map<const Vec<dim>>(m.velocity);
    }
    if (f.particles < min_particles) {
      dust.add(f.mass);
      continue;
    }
    f.centre /= f.mass;
    f.velocity /= f.mass;
    out.push_back(f);
  }
  return out;
}

/// Every rank's fragments on every rank, heaviest first (equal masses: by smallest id).
template <int dim>
std::vector<Fragment<dim>> order_on_every_rank(const std::vector<Fragment<dim>>& mine,
                                               const Ranks& ranks) {
  std::vector<char> bytes;
  for (const Fragment<dim>& f : mine) append_record(bytes, f);
  std::vector<int> sizes;
  bytes = ranks.gather(bytes, sizes);
  std::vector<Fragment<dim>> all = records_of<Fragment<dim>>(bytes);
  std::sort(all.begin(), all.end(), [](const Fragment<dim>& x, const Fragment<dim>& y) {
    return x.mass != y.mass ? x.mass > y.mass : x.smallest_id < y.smallest_id;
  });
  bytes.clear();
  for (const Fragment<dim>& f : all) append_record(bytes, f);
  ranks.broadcast(bytes);
  return records_of<Fragment<dim>>(bytes);
}

}  // namespace

template <int dim>
FragmentList<dim> find_fragments_across_ranks(const Particles<dim>& p,
                                              const NeighbourSearch<dim>& search,
                                              const DomainDecomposition<dim>* decomposition,
                                              std::size_t min_particles,
                                              const CrackSurface<dim>* cracks) {
  const Ranks& ranks = decomposition ? decomposition->ranks() : Ranks::single();
  const Slots slots{p.n_real, p.n_real + (decomposition ? decomposition->remote_ghosts() : 0)};
  Components c = join_own(p, search, slots, cracks);
  join_across_ranks(p, c, slots, decomposition, ranks);

  ExactMass masses[2];  // the ring's, the dust's
  masses[0].scale = masses[1].scale = mass_scale(p, ranks);
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (p.role[a] != Role::ring) continue;
    masses[0].add(p.mass[a]);
    if (c.label[a] == kNoFragment) masses[1].add(p.mass[a]);
  }
  const std::vector<Fragment<dim>> mine =
      sum_components(gather_members(p, c, ranks), min_particles, masses[1]);
  sum_over_ranks(masses, 2, ranks);

  FragmentList<dim> out;
  out.fragments = order_on_every_rank(mine, ranks);
  out.ring_mass = masses[0].value();
  out.dust_mass = masses[1].value();
  std::vector<std::pair<std::uint64_t, int>> index(out.fragments.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = {out.fragments[i].smallest_id, int(i)};
  std::sort(index.begin(), index.end());
  out.fragment_of.assign(p.n_real, -1);
  for (std::size_t a = 0; a < p.n_real; ++a) {
    const auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(c.label[a], -1));
    if (it != index.end() && it->first == c.label[a]) out.fragment_of[a] = it->second;
  }
  return out;
}

#define RINGFRAG_FRAGMENTS(dim)                                                            \
  template FragmentList<dim> find_fragments_across_ranks(                                  \
      const Particles<dim>&, const NeighbourSearch<dim>&, const DomainDecomposition<dim>*, \
      std::size_t, const CrackSurface<dim>*);
RINGFRAG_FRAGMENTS(1)
RINGFRAG_FRAGMENTS(2)
RINGFRAG_FRAGMENTS(3)
#undef RINGFRAG_FRAGMENTS

}  // namespace ringfrag::sph
