// The element failure rule of the FE model's erosion (docs/fem.md, "Erosion"): an element is
// eroded once `failed_points` of its quadrature points have failed (D >= D_c, Eq. 15; the
// library then holds no deviatoric stress and no tension there). This is LS-DYNA's NUMFIP of
// *MAT_ADD_EROSION (number of failed integration points before the element is deleted; its
// default 1). Inversion (det J <= 0) erodes an element whatever this rule says (fem/model.cpp).
#pragma once

#include <array>

#include "fem/hexahedron.hpp"
#include "shared_materials/material_state.hpp"

namespace ringfrag::fem {

/// Number of the element's points that have failed, among its first `used` (the points its rule
/// has: kPoints, or 1 for the one-point element).
int failed_point_count(const std::array<MaterialState, kPoints>& points, int used = kPoints);

/// True when at least `failed_points` (1 ... used) of the element's first `used` points have
/// failed.
bool erodes_by_failure(const std::array<MaterialState, kPoints>& points, int failed_points,
                       int used = kPoints);

}  // namespace ringfrag::fem
