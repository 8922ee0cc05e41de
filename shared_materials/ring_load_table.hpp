// (c') The recorded load of the products on the ring as a field over the ring's material
// (issue 12): the specific force g(t, r0, z0) [m/s^2], radial and axial, that the products exerted
// on the ring material which started at (r0, z0) of the ring's section, averaged around the
// ring. The SPH ring on its charge records it as ring_load.csv (docs/sph.md, "Recorded ring
// load": the products' pair forces on the ring particles of each cell of the initial section,
// over the cell's mass), and both solvers replay it on the ring alone with
// `bore/loading = recorded load` and `bore/load file = PATH`: each particle, or each element's
// nodes, receive g times their mass, radially along their current radius and axially. Unlike
// the bore table (a pressure on the bore per axial bin) this keeps where on the material the
// products push, and in which direction: the axial push on the end faces and corners that
// confines them (docs/fem.md, "Inversions").
//
// File format (CSV, SI units; '#' lines and blank lines skipped):
//
//     time_s,r0_m,z0_m,radial_m_s2,axial_m_s2
//     0,0.0198,0.00079,0,0
//     0,0.0198,0.00238,0,0
//     ...
//
// One row per cell and time, sorted by time; within a time the cells in the same order at every
// time: r0 increasing, and within one r0, z0 increasing, over a tensor grid (every r0 with the
// same z0 values). The cells tile the section: each ends midway to its neighbours, the end cells
// as far beyond their centres as halfway to the neighbour. Lookup for a piece of material that
// started in [r_lo, r_hi] x [z_lo, z_hi] (a particle's layer cell, an element): the mean of the
// cells' g weighted by their share of its volume (overlap of r dr dz), so that the force each
// recorded cell carried lands on the same material whatever the replay's resolution; linear in
// time; 0 before the first time, the last time's values held after it. A file that breaks these
// rules is refused with an InputError naming the file and line.
#pragma once

#include <istream>
#include <memory>
#include <string>
#include <vector>

namespace ringfrag {

class Scope;

/// Specific force of the products on the ring [m/s^2]: along the current radius, and along +z.
struct RingLoadSample {
  double radial = 0, axial = 0;
};

class RecordedRingLoad {
 public:
  static RecordedRingLoad from_file(const std::string& path);
  /// `origin` names the stream in error messages.
  static RecordedRingLoad from_stream(std::istream& in, const std::string& origin);

  /// times, r0 and z0 strictly increasing; values[2 * ((i * r0.size() + j) * z0.size() + k)]
  /// (radial, then axial) at (times[i], r0[j], z0[k]).
  RecordedRingLoad(std::vector<double> times, std::vector<double> r0, std::vector<double> z0,
                   std::vector<double> values);

  /// One cell's share of a piece of material.
  struct CellWeight {
    std::size_t cell;
    double weight;
  };
  /// The cells that the material which started in [r_lo, r_hi] x [z_lo, z_hi] [m] overlaps,
  /// with their shares of its volume (summing to 1; beyond the section: the end cells).
  std::vector<CellWeight> overlap(double r_lo, double r_hi, double z_lo, double z_hi) const;
  /// g at time t [s] on the material with these cell shares.
  RingLoadSample acceleration(double time, const std::vector<CellWeight>& shares) const;
  /// g at time t [s] on the material that started at radius r0 and height z0 [m] (its cell).
  RingLoadSample acceleration(double time, double r0, double z0) const;

  const std::vector<double>& times() const { return times_; }

 private:
  RingLoadSample at(std::size_t time_index, const std::vector<CellWeight>& shares) const;
  std::vector<double> times_, r0_, z0_, values_;
  std::vector<double> r_edges_, z_edges_;  ///< cell boundaries: midway, the ends extended
};

/// The recorded load named by `scope/load file` when `scope/loading = recorded load`, else null.
/// Paths as for the bore table (relative to the case file's folder).
std::shared_ptr<const RecordedRingLoad> make_recorded_load(const Scope& scope);

}  // namespace ringfrag
