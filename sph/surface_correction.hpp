// The kernel-moment corrections for the empty part of a strength particle's support at a free
// surface (docs/sph.md, "The end faces" and "The hoop force"): the moment over every neighbour,
// M_all = -sum_b V_b x_ab (x) grad_a W_ab (RateSums::filled_moment), is ~ I inside and where the
// products fill the support, and is cut across a free face (M_nn ~ 0.5, ~ 0.8 along it).
#pragma once
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>

#include "shared_materials/tensor.hpp"

namespace ringfrag::sph {

template <int dim>
using MomentBlock = Eigen::Matrix<double, dim, dim, Eigen::RowMajor>;

/// det M_all from which a particle is inside (its surface moment is I), and up to which it is
/// in a surface layer (M_all in full), for both corrections.
constexpr double inside_det = 0.9, surface_layer_det = 0.6;

/// The moment the divergence and momentum corrections invert: M_all in a surface layer (det
/// M_all <= 0.6; a flat face's layer ~ 0.3), the identity inside (det >= 0.9, the next layer ~
/// 0.93), blended linearly between. Inside, M_all differs from I only by the lattice's
/// anisotropy (M_tt 1.01 against M_rr 0.99 in the ring), whose correction made the ring
/// decelerate less and drift from the FE (docs/sph.md, "The end faces").
template <int dim>
MomentBlock<dim> surface_moment(const MomentBlock<dim>& all) {
  const double w =
      std::clamp((inside_det - all.determinant()) / (inside_det - surface_layer_det), 0.0, 1.0);
  return (1.0 - w) * MomentBlock<dim>::Identity() + w * all;
}

/// L of the momentum correction, padded to 3 x 3: the inverse of surface_moment(M_all) with its
/// eigenvalues (M is symmetric: x_ab (x) grad W ~ x_ab (x) x_ab) raised to at least
/// `smallest_eigenvalue`, so L <= 1 / smallest_eigenvalue; the identity where det < 0.05 (too
/// few neighbours: dust, a thin strand). A face layer has M ~ 0.8 along the face (its hoop,
/// corrected in full) and ~ 0.5 across it; an edge where a face meets the bore or the outer
/// surface ~ 0.65 along it (det 0.07-0.2 at 1.5 mm, 30 us). Inverted in full (det >= 0.05), the
/// 1.5-mm ring carried 1.00 of its hoop force and the colliding rubber rings (hard cases, dx = 2
/// mm) blew up at 35 ms, the doubled stiffness across their faces; raised to 0.6 they tore at 36
/// ms; raised to 0.75 (the default, `momentum correction floor`) they bounce apart whole, at dx =
/// 1 mm too once the artificial stress is corrected with the same L
/// (Simulation::flag_artificial_stress), and the ring carries 0.96-0.985 of its hoop force
/// (`compare/hoop_force.py`; docs/sph.md, "The hoop force"). The steel rings raise them to 0.6
/// since 2026-12-25: with their surface strain rate read with L, 0.75 left the thinning wall
/// passing on 0.88-0.94 of its hoop force (docs/sph.md, "The surface strain rate").
template <int dim>
Tensor3 momentum_correction(const MomentBlock<dim>& all, double smallest_eigenvalue = 0.75) {
  constexpr double smallest_det = 0.05;
  Tensor3 correction = Tensor3::Identity();
  if (all.determinant() >= inside_det) return correction;  // surface_moment is I
  const MomentBlock<dim> moment = surface_moment<dim>(all);
  const double det = moment.determinant();
  if (!(det > smallest_det && det < 5.0)) return correction;
  // The closed-form solver of the 2 x 2 / 3 x 3 symmetric eigenproblem: the iterative QR took
  // 3.7 % of a ring run's time (perf, 1.5 mm); the L of the two agree to 1e-14 on 1e5 random
  // moments I + E, |E_ij| < 0.3, near-degenerate ones included (a stand-alone check)
  Eigen::SelfAdjointEigenSolver<MomentBlock<dim>> eigen;
  eigen.computeDirect(0.5 * (moment + moment.transpose()));
  const auto raised = eigen.eigenvalues().cwiseMax(smallest_eigenvalue);
  correction.template topLeftCorner<dim, dim>() =
      eigen.eigenvectors() * raised.cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose();
  return correction;
}

}  // namespace ringfrag::sph
