// The kernel-moment corrections for the empty part of a strength particle's support at a free
// surface (docs/sph.md, "The end faces" and "The hoop force"): the moment over every neighbour,
// M_all = -sum_b V_b x_ab (x) grad_a W_ab (RateSums::filled_moment), is ~ I inside and where the
// products fill the support, and is cut across a free face (M_nn ~ 0.5, ~ 0.8 along it).
#pragma once
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>

#include "shared_materials/tensor.hpp"

namespace ringfrag::sph {

template <int dim>
using MomentBlock = Eigen::Matrix<double, dim, dim, Eigen::RowMajor>;

/// The moment the divergence and momentum corrections invert: M_all in a surface layer (det
/// M_all <= 0.6; a flat face's layer ~ 0.3), the identity inside (det >= 0.9, the next layer ~
/// 0.93), blended linearly between. Inside, M_all differs from I only by the lattice's
/// anisotropy (M_tt 1.01 against M_rr 0.99 in the ring), whose correction made the ring
/// decelerate less and drift from the FE (docs/sph.md, "The end faces").
template <int dim>
MomentBlock<dim> surface_moment(const MomentBlock<dim>& all) {
  constexpr double inside = 0.9, surface = 0.6;
  const double w = std::clamp((inside - all.determinant()) / (inside - surface), 0.0, 1.0);
  return (1.0 - w) * MomentBlock<dim>::Identity() + w * all;
}

/// L = surface_moment(M_all)^-1 of the momentum correction, padded to 3 x 3; the identity where
/// det < 0.05 (a particle with too few neighbours: dust, a thin strand). The edges where a face
/// meets the bore or the outer surface have det 0.07-0.2 (1.5-mm ring, 30 us) and are corrected:
/// with the rate corrections' 0.2 the ring carried 0.93 of its hoop force instead of 1.00
/// (`compare/hoop_force.py`).
template <int dim>
Tensor3 momentum_correction(const MomentBlock<dim>& all) {
  const MomentBlock<dim> moment = surface_moment<dim>(all);
  const double det = moment.determinant();
  Tensor3 correction = Tensor3::Identity();
  if (det > 0.05 && det < 5.0) correction.template topLeftCorner<dim, dim>() = moment.inverse();
  return correction;
}

}  // namespace ringfrag::sph
