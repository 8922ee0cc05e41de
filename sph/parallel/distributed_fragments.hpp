// Fragments of a ring whose particles are spread over the MPI ranks, without gathering the ring
// (docs/sph.md, "Distributed runs": Fragments).
//
// The link between two intact ring particles is sph/fragments.hpp's (|x_a - x_b| < h_a + h_b,
// or a bond), looked for among the solver's neighbour candidates, which hold every pair within
// h_a + h_b + skin at the last rebuild and this rank's copies of the other ranks' particles near
// its region (their positions and h as refreshed after the material update). Each rank joins its
// own particles (union-find); a component's label is the smallest global id in it, which crosses
// the ranks through the copies until no label falls (one exchange of 8 bytes per copy and one
// reduction per pass; a component crossing k cuts needs about k passes). Each component's sums
// (mass, centre, velocity) are taken on one rank (label mod rank count) over its members in id
// order, so they are bitwise those of one rank; the ring's and the dust's masses are exact
// integer sums of the masses (scaled by one power of two), which no order changes. Only the
// fragments (components of at least `min_particles`) go to rank 0 to be ordered; every rank
// gets the list. Memory: O(particles of the rank).
#pragma once

#include "sph/fragments.hpp"
#include "sph/parallel/domain_decomposition.hpp"
#include "sph/parallel/ranks.hpp"

namespace ringfrag::sph {

/// The fragments of the current state, on every rank, with fragment_of for the rank's real
/// particles. `search` holds the candidate lists of `p` (its real particles, then the other
/// ranks' copies of `decomposition`, then the boundary ghosts, whose links count as their
/// source's); `decomposition` null: one rank. `cracks`: the failed particles that cut bonds
/// (one rank only). Collective.
template <int dim>
FragmentList<dim> find_fragments_across_ranks(const Particles<dim>& p,
                                              const NeighbourSearch<dim>& search,
                                              const DomainDecomposition<dim>* decomposition,
                                              std::size_t min_particles = 2,
                                              const CrackSurface<dim>* cracks = nullptr);

}  // namespace ringfrag::sph
