// Material-point driver: one point of a Material driven along a homogeneous loading path.
//
//   uniaxial stress  axial rate of deformation prescribed, the two lateral stresses kept at zero
//                    by iterating on the lateral rate of deformation every step (tension test,
//                    SHPB test);
//   uniaxial strain  axial rate prescribed, lateral rates zero (plate impact, shock).
// Density follows from the volumetric rate (rho' = -rho tr D), the specific internal energy from
// the stress power (e' = sigma : D / rho), as in the solvers; the Material seam does the rest.
// Strains are true (logarithmic) strains; compression uses a negative strain rate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shared_materials/material.hpp"

namespace ringfrag {

enum class LoadPath { uniaxial_stress, uniaxial_strain };
LoadPath load_path_from_name(const std::string& name);  ///< "uniaxial stress" | "uniaxial strain"

struct PathSettings {
  LoadPath path = LoadPath::uniaxial_stress;
  double strain_rate = 1e-3;         ///< axial true strain rate [1/s], negative in compression
  double max_strain = 0.3;           ///< |axial true strain| at the end [-]
  int steps = 2000;                  ///< number of equal time steps
  double initial_temperature = 293;  ///< [K]
  std::uint64_t point_id = 0;        ///< global id for the initial-damage field
  bool stop_at_failure = true;       ///< end the path one sample after the point fails
};

struct PathSample {
  double time;                 ///< [s]
  double strain;               ///< axial true strain [-]
  double stress;               ///< axial Cauchy stress [Pa]
  double equivalent_stress;    ///< von Mises [Pa]
  double pressure;             ///< [Pa]
  double plastic_strain;       ///< [-]
  double plastic_strain_rate;  ///< [1/s]
  double temperature;          ///< [K]
  double damage;               ///< [-]
  double triaxiality;          ///< [-]
  double density;              ///< [kg/m^3]
  bool failed;
};

/// Drives one point from its initial state along `settings`; the first sample is the initial state.
std::vector<PathSample> drive_material_point(const Material& material,
                                             const PathSettings& settings);

/// Writes the samples as CSV with a header line (SI units in the column names).
void write_path_csv(const std::string& file, const std::vector<PathSample>& samples,
                    const std::string& comment);

}  // namespace ringfrag
