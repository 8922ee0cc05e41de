// Particle layouts of the ring scenes (`ring`, `ring pressure`, `gurney`): where the particles
// of one material's cylindrical region go and how much volume each one stands for
// (docs/sph.md, "Particle layouts").
//
// - cubic: the study's cubic (in 2D square) lattice of spacing dx, points at (i + 1/2) dx in x
//   and y (symmetric about the axis) and (k + 1/2) dx in z, those inside the region kept. Its
//   points do not fill the region's volume (the 1:1 ring at dx = 1.5 mm: 3.4 % short), so each
//   stands for an equal share of the region's exact volume.
// - cylindrical: ring-conforming layers. n_r = round((ro - ri) / dx) radial layers of equal
//   thickness dr, in 3D n_z = round(L / dx) axial layers of equal thickness dz in each axial
//   segment of length L (so two regions that share a segment face have layer faces there); in
//   each ring layer (radial k, axial l), at the mid radius r_k, n_theta = 2 pi r_k / dx rounded
//   to the nearest odd integer (an even n_theta would make the layer symmetric under a 180 or
//   90 degree rotation, as the cubic lattice is) particles at equal angles 2 pi (j + phi_kl) /
//   n_theta, each the cell of volume pi (r_k+^2 - r_k-^2) dz / n_theta. The phase phi_kl in [0, 1)
//   is a hash of (`layout seed`, region, k, l): no layer lines up with another and no mirror or
//   rotation symmetry remains. The cells tile the region, so its mass is exact. A region down to
//   the axis (ri = 0, the charge) has a small ring of about 3 particles at r = dr / 2; a layer of
//   one particle would sit on the axis.
// Either layout optionally jittered: each coordinate moved by up to +-jitter dx / 2.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "shared_materials/parameters.hpp"
#include "sph/particles.hpp"

namespace ringfrag::sph {

enum class Layout { cubic, cylindrical };

/// The case entries `layout`, `layout jitter` and `layout seed` (read_layout says why their
/// defaults are what they are).
struct LayoutChoice {
  Layout layout = Layout::cylindrical;
  double jitter = 0;       ///< fraction of dx [-]
  std::uint64_t seed = 1;  ///< layer phases and jitter
};

/// Reads the layout entries of a ring case; an unknown `layout` stops with an InputError that
/// lists the allowed names.
LayoutChoice read_layout(const Parameters& parameters);

/// The part of a cylinder about the z axis that one material fills: inner_radius <= r <
/// outer_radius (inner_radius 0: a full cylinder), in 3D between the first and the last of
/// `z_faces` (ascending), each interval between two faces an axial segment with its own layers.
struct CylinderRegion {
  double inner_radius = 0;      ///< [m]
  double outer_radius = 0;      ///< [m]
  std::vector<double> z_faces;  ///< [m], 3D only
  /// The exact volume pi (ro^2 - ri^2) (z_last - z_first) in 3D, the area pi (ro^2 - ri^2) in 2D.
  double volume(int dim) const;
};

/// One particle of a layout.
template <int dim>
struct Site {
  Vec<dim> position;  ///< [m]
  double volume;      ///< of the cell the particle stands for [m^dim]
  int radial_layer;   ///< 0: the layer at the inner radius (the ring's bore surface); cubic:
                      ///< floor((r - ri) / dx)
};

template <int dim>
using SiteVisitor = std::function<void(const Site<dim>&)>;

/// Calls `visit` for each particle of `region` for spacing `dx` in the chosen layout, one at a
/// time, so that a rank building its share never holds the whole layout (docs/sph.md,
/// "Distributed runs"). `region_key` tells the regions of one scene apart in the hashes (layer
/// phases, jitter). Deterministic: the same sites in the same order on every rank and for any
/// thread count.
template <int dim>
void for_each_site(const CylinderRegion& region, const LayoutChoice& choice, double dx,
                   std::uint64_t region_key, const SiteVisitor<dim>& visit);

}  // namespace ringfrag::sph
