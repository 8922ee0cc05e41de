// The ring and its charge (REFERENCE.md section 1), read from the case file's `ring` section by
// both solvers with the same names, defaults and ranges.
#pragma once

#include "shared_materials/parameters.hpp"

namespace ringfrag {

struct RingDimensions {
  double inner_radius;            ///< bore radius [m]
  double outer_radius;            ///< [m]
  double height;                  ///< axial height of the steel ring [m]
  double charge_extension_left;   ///< charge beyond the ring's lower face (initiation side) [m]
  double charge_extension_right;  ///< charge beyond the ring's upper face [m]
};

/// Reads `ring/...`; stops with an InputError naming the entry when out of range.
RingDimensions read_ring_dimensions(const Parameters& p);

}  // namespace ringfrag
