// What both solvers report of the ring at one instant: the first columns of their history.csv,
// and the rule that picks the ring's mid-wall third for the hoop stress. Defined once here, so
// that compare/ reads the SPH and the FE histories by the same names and the two mid-wall
// hoop stresses sample the same part of the wall.
#pragma once

#include <cmath>
#include <ostream>
#include <string>

namespace ringfrag {

/// The ring columns, in this order, first in every solver's history.csv; a solver appends its
/// own after them (SPH: max_pressure_pa, max_pressure_x_m; FE: external_work_j, ...).
inline std::string ring_history_header() {
  return "time_s,ring_mean_radius_m,ring_mean_radial_velocity_mps,ring_hoop_stress_mid_pa,"
         "ring_max_damage,failed_mass_fraction,kinetic_energy_j,internal_energy_j,"
         "total_energy_j";
}

/// The values of those columns at one instant.
struct RingHistory {
  double time = 0;                  ///< [s]
  double mean_radius = 0;           ///< mass-weighted over the ring's intact material [m]
  double mean_radial_velocity = 0;  ///< mass-weighted [m/s]
  double hoop_stress_mid = 0;       ///< mean sigma_theta_theta of the mid-wall third [Pa]
  double max_damage = 0;            ///< [-]
  /// Failed (SPH) or eroded (FE) ring mass over the ring mass [-].
  double failed_mass_fraction = 0;
  double kinetic_energy = 0, internal_energy = 0, total_energy = 0;  ///< [J]
};

/// The values comma-separated, with 9 significant digits, without a line end.
inline void write_ring_history(std::ostream& out, const RingHistory& h) {
  const auto precision = out.precision(9);
  out << h.time << ',' << h.mean_radius << ',' << h.mean_radial_velocity << ',' << h.hoop_stress_mid
      << ',' << h.max_damage << ',' << h.failed_mass_fraction << ',' << h.kinetic_energy << ','
      << h.internal_energy << ',' << h.total_energy;
  out.precision(precision);
}

/// The mid-wall third of the ring: the material points (SPH particles, FE element centroids)
/// whose radius lies within 1/6 of the current wall thickness (largest minus smallest radius
/// of the ring's intact material) of the ring's mass-weighted mean radius.
struct MidWallBand {
  double mean_radius;  ///< [m]
  double half_width;   ///< [m]
  MidWallBand(double mean, double smallest_radius, double largest_radius)
      : mean_radius(mean), half_width((largest_radius - smallest_radius) / 6.0) {}
  bool contains(double radius) const { return std::fabs(radius - mean_radius) <= half_width; }
};

}  // namespace ringfrag
