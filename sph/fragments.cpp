#include "sph/fragments.hpp"

#include "sph/parallel/distributed_fragments.hpp"

namespace ringfrag::sph {

// One rank's particles: the distributed detection with no other rank (one implementation of
// the link and the sums).
template <int dim>
FragmentList<dim> find_fragments(const Particles<dim>& p, const NeighbourSearch<dim>& search,
                                 std::size_t min_particles, const CrackSurface<dim>* cracks) {
  return find_fragments_across_ranks<dim>(p, search, nullptr, min_particles, cracks);
}

template FragmentList<1> find_fragments(const Particles<1>&, const NeighbourSearch<1>&, std::size_t,
                                        const CrackSurface<1>*);
template FragmentList<2> find_fragments(const Particles<2>&, const NeighbourSearch<2>&, std::size_t,
                                        const CrackSurface<2>*);
template FragmentList<3> find_fragments(const Particles<3>&, const NeighbourSearch<3>&, std::size_t,
                                        const CrackSurface<3>*);

}  // namespace ringfrag::sph
