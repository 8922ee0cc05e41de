// Fragments of a ring whose particles are spread over the MPI ranks.
//
// The ring particles (position, velocity, mass, h, id, whether intact) are gathered to rank 0,
// sorted by global id, and the serial fragment detection (sph/fragments.hpp) runs there on its
// own neighbour search over them: the link criterion |x_a - x_b| < h_a + h_b between intact ring
// particles is the solver's, so components spanning ranks join as in a serial run. The id order
// makes every fragment sum (mass, centre, velocity) the same on any rank count, bitwise. Rank 0
// holds a copy of every ring particle meanwhile (a Particles record, ~0.7 kB each: 70 MB for
// 1e5 ring particles). One rank runs the same code (no MPI needed).
#pragma once

#include "sph/fragments.hpp"
#include "sph/parallel/ranks.hpp"

namespace ringfrag::sph {

/// On rank 0: the full list. On every rank: fragment_of for its own real particles (the other
/// members are empty on the other ranks). Collective.
/// `cracks`: the failed particles that cut bonds (one rank only; Simulation refuses them on more).
template <int dim>
FragmentList<dim> find_fragments_across_ranks(const Particles<dim>& p, const Ranks& ranks,
                                              std::size_t min_particles = 2,
                                              const CrackSurface<dim>* cracks = nullptr);

}  // namespace ringfrag::sph
