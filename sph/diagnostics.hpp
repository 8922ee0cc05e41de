// Ring diagnostics of one instant: the columns of history.csv.
//
// Ring quantities are over the (active) ring particles; the radial direction is in the x-y plane
// (3D ring, 2D section) or along x (1D). Energy columns are over all particles, with the energy
// carried out by removed particles and the work of prescribed surface pressures in the total.
#pragma once

#include <string>
#include <vector>

#include "run_support/ring_history.hpp"
#include "sph/scene.hpp"

namespace ringfrag::sph {

/// One row of history.csv: the ring columns both solvers write (run_support/ring_history.hpp),
/// then the SPH solver's own.
struct HistoryRow {
  RingHistory ring;
  double max_pressure = 0;           ///< over all particles [Pa]
  double max_pressure_position = 0;  ///< x of the particle with max pressure [m]
};

std::string history_header();
std::string history_line(const HistoryRow& row);

template <int dim>
HistoryRow measure(const Simulation<dim>& simulation);

/// Axial bins of bore_pressure.csv: `count` bins of equal width (about dx) over the ring's
/// initial axial extent (ring particles' z range plus dx/2 at each end: [0, h] on the lattice).
struct BoreBins {
  double z_lower = 0, width = 0;  ///< [m]
  int count = 0;
  double centre(int k) const { return z_lower + (k + 0.5) * width; }
};
/// The bins for the ring particles of `p` (3D ring scene), dx the lattice spacing [m].
BoreBins bore_bins(const Particles<3>& p, double dx);

/// The products' pressure on the bore per bin (docs/sph.md, "Recorded bore pressure"): the bore
/// radius r_s of a bin is the smallest radius of its active ring particles; the bin's value is
/// the mean pressure of the active explosive particles in it with |r - r_s| <= h (their
/// smoothing length), 0 where there are none. Pressure compression positive [Pa].
std::vector<double> bore_pressure_profile(const Particles<3>& p, const BoreBins& bins);

/// "time_s,z_m,pressure_pa", and the rows of one instant in that format (one per bin, z
/// increasing): what shared_materials' TabulatedBorePressure reads.
std::string bore_pressure_header();
std::string bore_pressure_lines(double time, const BoreBins& bins,
                                const std::vector<double>& pressure);

}  // namespace ringfrag::sph
