// Failure strain of a material point in a homogeneous test, and the calibration of one damage
// constant so that a model fails at a prescribed equivalent plastic strain.
//
// Used to set the default LEf and DRf constants (the study gives none): each is chosen so that
// the point fails, in quasi-static isothermal uniaxial tension at room temperature, at the
// plastic strain where JCf fails there (docs/damage_calibration.md).
#pragma once

#include <string>

#include "tools/material_point/material_point.hpp"

namespace ringfrag {

/// Equivalent plastic strain at which the point fails along `path` (linear interpolation of D
/// to D_c within the failing step); NaN if it does not fail by the end of the path.
double failure_plastic_strain(const Material& material, const PathSettings& path);

struct FailureStrainFit {
  double value;           ///< fitted constant
  double failure_strain;  ///< failure plastic strain with that constant
  int iterations;
};

/// Bisection (in log space) on the constant `entry` (a full case-file path, e.g.
/// "steel/damage/S") between `lower` and `upper` until the failure strain matches `target`
/// within `tolerance` (absolute). The failure strain must be monotone in the constant over the
/// bracket; InputError otherwise.
FailureStrainFit match_failure_strain(const Parameters& base, const std::string& material,
                                      const std::string& entry, double lower, double upper,
                                      double target, const PathSettings& path,
                                      double tolerance = 1e-4);

}  // namespace ringfrag
