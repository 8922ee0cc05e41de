// Fragments of the FE ring: connected sets of intact (not eroded) elements.
//
// Two intact elements belong to one fragment when they share a face: the mesh is conforming, so
// a face is where two elements exchange stress. A crack is a layer of eroded elements; unlike
// the SPH link (the kernel support, sph/fragments.hpp) it separates its two sides at once,
// however close they still are. Eroded elements and intact groups smaller than
// `min_elements` (default 2, as the SPH's particles) are "dust". Plain C++ (no deal.II):
// the model gathers its elements' records (ExplicitModel::element_pieces) and this sorts them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "shared_materials/tensor.hpp"

namespace ringfrag::fem {

/// What the fragment search needs of one element.
struct ElementPiece {
  std::int64_t cell = 0;                   ///< coarse cell number (unique over the ranks)
  std::array<std::int64_t, 6> neighbours;  ///< face neighbours' cell numbers, -1: boundary face
  double mass = 0;                         ///< rho0 V0 [kg]
  Vector3 centre = Vector3::Zero();        ///< current centroid [m]
  Vector3 velocity = Vector3::Zero();      ///< mean nodal velocity [m/s]
  bool eroded = false;
};

struct ElementFragment {
  double mass = 0;  ///< [kg]
  std::size_t elements = 0;
  Vector3 centre = Vector3::Zero();    ///< centre of mass [m]
  Vector3 velocity = Vector3::Zero();  ///< of the centre of mass [m/s]
  std::int64_t smallest_cell = 0;      ///< tie-breaker for a stable order
};

struct ElementFragmentList {
  std::vector<ElementFragment> fragments;  ///< heaviest first (ties: the smallest cell first)
  double dust_mass = 0;                    ///< eroded elements and groups below the minimum [kg]
  double ring_mass = 0;                    ///< [kg]
};

/// The fragments of all elements (every rank's pieces, in any order: the result does not
/// depend on it).
ElementFragmentList find_element_fragments(std::vector<ElementPiece> pieces,
                                           std::size_t min_elements = 2);

}  // namespace ringfrag::fem
