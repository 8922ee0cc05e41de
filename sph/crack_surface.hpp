// The crack surface of the total-Lagrangian bonds (docs/sph.md, "Total-Lagrangian steel: bonds
// cut by a crack").
//
// A failed particle loses its own bonds, but its neighbours stay bonded to each other across it:
// the bonds reach 2 h0 = 2.4 dx, so one failed layer leaves the body whole, and a through-crack
// needs a band of about three failed particles. Without this the 1:1 ring on its charge did not
// break by 120 us with 15.6 % of its steel failed (the FE, on the same load, in 7 pieces): the
// failure spread through the bulk. An FE element that erodes removes its stiffness from the
// mesh; here a failed particle removes the bonds it lies on, the visibility criterion of
// meshfree methods (Belytschko, Krongauz, Fleming, Organ & Krysl 1996, Comput. Methods Appl.
// Mech. Engrg. 139, 3), in the reference configuration:
//   the bond a-b is cut when a failed particle c of the material lies between X_a and X_b,
//   0 < (X_c - X_a).(X_b - X_a) / |X_b - X_a|^2 < 1, within rho_c of the segment,
// with rho_c = (cut radius) x V0_c^(1/dim). A plane of failed particles at spacing dx is crossed
// by no bond once rho_c > dx / sqrt 2 (the farthest point of a square cell from its corners):
// the default factor 0.75 cuts every bond across a complete failed layer.
//
// The record is rebuilt every step from the particles' failure flags (the failed particles stay
// in the arrays when they leave the domain), so it needs no state of its own in checkpoints.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sph/particles.hpp"

namespace ringfrag::sph {

template <int dim>
class CrackSurface {
 public:
  /// Collects the failed particles of the materials flagged in `cut_radius_factor` (> 0 there:
  /// the factor of rho_c above; 0: no cuts) and hashes their initial places into cells of size
  /// `cell_size` [m] (at least the longest bond plus twice the largest rho_c).
  void rebuild(const Particles<dim>& p, const std::vector<double>& cut_radius_factor);

  bool empty() const { return points_.empty(); }

  /// Whether some failed particle lies within `distance` [m] of the initial place X.
  bool near(const Vec<dim>& x, double distance) const;

  /// Whether the bond between initial places X_a and X_b is cut (the criterion above).
  bool cuts(const Vec<dim>& xa, const Vec<dim>& xb) const;

 private:
  struct Point {
    Vec<dim> place;  ///< X_c [m]
    double radius;   ///< rho_c [m]
  };
  using Cell = Eigen::Matrix<std::int64_t, dim, 1>;
  std::uint64_t key(const Cell& c) const;
  Cell cell_of(const Vec<dim>& x) const;
  template <class Visit>
  bool any_in_box(const Vec<dim>& lower, const Vec<dim>& upper, Visit&& visit) const;

  std::vector<Point> points_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  double cell_size_ = 1;
  double max_radius_ = 0;
};

}  // namespace ringfrag::sph
