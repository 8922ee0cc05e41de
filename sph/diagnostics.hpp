// Ring diagnostics of one instant: the columns of history.csv.
//
// Ring quantities are over the (active) ring particles; the radial direction is in the x-y plane
// (3D ring, 2D section) or along x (1D). Energy columns are over all particles, with the energy
// carried out by removed particles and the work of prescribed surface pressures in the total.
#pragma once

#include <array>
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

/// The bin of x among `count` bins of `width` from `lower`, the end bins taking what lies beyond.
int clamped_bin(double x, double lower, double width, int count);

/// Axial bins of bore_pressure.csv: `count` bins of equal width (about dx) over the ring's
/// initial axial extent (ring particles' z range plus dx/2 at each end: [0, h] on the lattice).
struct BoreBins {
  double z_lower = 0, width = 0;  ///< [m]
  int count = 0;
  std::vector<double> initial_bore_radius;  ///< r_s of each bin at the start [m]
  double centre(int k) const { return z_lower + (k + 0.5) * width; }
  /// The bin of height z, the end bins beyond the ends (an extruded corner stays in its bin).
  int clamped_bin(double z) const { return sph::clamped_bin(z, z_lower, width, count); }
};
/// The bins for the ring particles of `p` (3D ring scene), dx the lattice spacing [m].
BoreBins bore_bins(const Particles<3>& p, double dx);

/// The bore radius r_s of each bin: the smallest radius of its active ring particles [m].
std::vector<double> bore_radius_profile(const Particles<3>& p, const BoreBins& bins);

/// The load of the products on the ring per bin, as the bore pressure that the ring pressure
/// scenes of both solvers turn back into the same force (docs/sph.md, "Recorded bore loading"):
/// the radial component of `force` (the pair forces of the explosive particles on the ring,
/// Simulation::pair_forces) on the bin's active ring particles, over the area those scenes load,
/// 2 pi a w (r_s / r_s0) (a the ring's inner radius, w the bin's width, r_s / r_s0 the bin's bore
/// radius over its initial one). Compression positive [Pa].
std::vector<double> bore_load_profile(const Particles<3>& p, const std::vector<Vec<3>>& force,
                                      const BoreBins& bins, double inner_radius);

/// Radial bins of the end faces' recording: `count` bins of width dx from half the bore radius
/// to four outer radii (the ring reaches about twice its radius by 60 us), and the height that
/// parts the lower end's particles from the upper end's (the middle of the bore bins).
struct EndBins {
  double r_lower = 0, width = 0, z_middle = 0;  ///< [m]
  int count = 0;
  double centre(int k) const { return r_lower + (k + 0.5) * width; }
  int clamped_bin(double r) const { return sph::clamped_bin(r, r_lower, width, count); }
};
EndBins end_bins(const BoreBins& bore, double inner_radius, double outer_radius, double dx);

/// The products' load on the two end faces per radial bin, lower end first: the axial component
/// of `force` on the active ring particles of that half whose current radius is in the bin, over
/// the bin's annulus 2 pi r w, as the pressure pushing into the ring (+z on the lower end, -z on
/// the upper) [Pa]. Particles beyond the last bin are in it.
std::array<std::vector<double>, 2> end_load_profiles(const Particles<3>& p,
                                                     const std::vector<Vec<3>>& force,
                                                     const EndBins& bins);

/// The cells of ring_load.csv: the ring's initial section [inner, outer radius] x [0, height]
/// (the ring stands on z = 0) in n_r x n_z cells of about dx, the cylindrical layout's layers.
struct SectionCells {
  double r_lower = 0, r_width = 0, z_lower = 0, z_width = 0;  ///< [m]
  int n_r = 0, n_z = 0;
  int count() const { return n_r * n_z; }
  /// The cell of the material that started at x0 (r-major: r index * n_z + z index), clamped.
  int cell(const Vec<3>& x0) const;
  double r_centre(int c) const { return r_lower + (c / n_z + 0.5) * r_width; }
  double z_centre(int c) const { return z_lower + (c % n_z + 0.5) * z_width; }
};
SectionCells section_cells(double inner_radius, double outer_radius, double height, double dx);

/// The products' load on the ring as a specific force per cell of the initial section
/// (shared_materials/ring_load_table.hpp): for each cell, the sum of `force` on the active ring
/// particles that started in it, radial (along each particle's current radius) and axial, over
/// their mass [m/s^2]; (radial, axial) per cell. A cell without particles gets 0.
std::vector<double> ring_load_profile(const Particles<3>& p, const std::vector<Vec<3>>& force,
                                      const SectionCells& cells);

/// "time_s,COORDINATE,pressure_pa" (COORDINATE z_m for the bore, r_m for the end faces), and the
/// rows of one instant in that format (one per coordinate value, increasing): what
/// shared_materials' TabulatedBorePressure reads.
std::string pressure_table_header(const std::string& coordinate);
std::string pressure_table_lines(double time, const std::vector<double>& coordinate,
                                 const std::vector<double>& pressure);

}  // namespace ringfrag::sph
