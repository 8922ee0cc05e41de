// Fragments: connected sets of intact ring particles.
//
// Link criterion: two intact (not failed) ring particles belong to one fragment when they are
// SPH neighbours, |x_a - x_b| < 2 h_ab: intact material within the kernel support still
// transmits stress between the two (the momentum equation couples them), so they move as one
// body. A crack is a layer of failed particles; once its faces are further apart than the
// support, the pieces count separately. The count therefore settles as the pieces fly apart:
// the run's end time must be late enough that it no longer changes (the history records it).
// Particles of a total-Lagrangian material (sph/total_lagrangian.hpp) are linked by their
// bonds instead: a crack is where the bonds are broken, whatever the distance across it.
// Failed ring particles are "dust"; so are intact particles in groups smaller than
// `min_particles` (default 2).
#pragma once

#include <vector>

#include "sph/neighbour_search.hpp"
#include "sph/particles.hpp"

namespace ringfrag::sph {

template <int dim>
struct Fragment {
  double mass = 0;  ///< [kg]
  std::size_t particles = 0;
  Vec<dim> centre = Vec<dim>::Zero();    ///< centre of mass [m]
  Vec<dim> velocity = Vec<dim>::Zero();  ///< of the centre of mass [m/s]
  std::uint64_t smallest_id = 0;         ///< tie-breaker for a stable order
};

template <int dim>
struct FragmentList {
  std::vector<Fragment<dim>> fragments;  ///< heaviest first
  std::vector<int> fragment_of;          ///< per real particle: index in `fragments`, -1 if none
  double dust_mass = 0;                  ///< failed ring particles and groups below the minimum
  double ring_mass = 0;
};

template <int dim>
class CrackSurface;

/// Fragments of the current state of one rank's particles; `search` holds candidate lists that
/// cover the current positions and h (sph/parallel/distributed_fragments.hpp for several ranks).
/// `cracks`: the failed particles that cut bonds (sph/crack_surface.hpp), none if null.
template <int dim>
FragmentList<dim> find_fragments(const Particles<dim>& p, const NeighbourSearch<dim>& search,
                                 std::size_t min_particles = 2,
                                 const CrackSurface<dim>* cracks = nullptr);

}  // namespace ringfrag::sph
