// The trilinear hexahedron (Q1) of the FE model: shape-function gradients in the current
// configuration at 2 x 2 x 2 Gauss points, the velocity gradient, and the nodal forces of a
// stress field, with mean dilatation (Nagtegaal, Parks & Rice 1974; Hughes 1980, the "B-bar"
// rate form): the volumetric part of the rate of deformation is replaced by its element
// average, so the element does not lock when the plastic flow is isochoric. The internal force
// is the exact work conjugate of that averaged rate, so the element conserves energy.
//
// Node order: deal.II's lexicographic vertex order, node v = i + 2 j + 4 k at the reference
// corner (i, j, k) of [0, 1]^3. Pure Eigen; no deal.II here, so it is unit-tested on its own.
#pragma once

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>

#include "shared_materials/tensor.hpp"

namespace ringfrag::fem {

constexpr int kNodes = 8;
constexpr int kPoints = 8;  ///< 2 x 2 x 2 Gauss points, q = a + 2 b + 4 c

using NodeVectors = std::array<Vector3, kNodes>;

/// Geometry of one element in a given configuration.
struct HexGeometry {
  /// grad_x N_v at each Gauss point [1/m]: shape_gradient[q][v].
  std::array<std::array<Vector3, kNodes>, kPoints> shape_gradient;
  std::array<double, kPoints> volume_weight;  ///< w_q det J_q [m^3]
  double volume = 0;                          ///< element volume [m^3]
  bool inverted = false;                      ///< some det J_q <= 0 (the element turned inside out)
  int points = kPoints;                       ///< points used: 8, or 1 (uniform strain)
};

/// Shape functions N_v at the Gauss points (for lumped masses and point positions).
double shape_value(int point, int node);

/// Geometry of the element with nodes at x (current or reference configuration).
HexGeometry hex_geometry(const NodeVectors& x);

/// The uniform-strain hexahedron (Flanagan & Belytschko 1981): one point whose gradients are
/// the element's volume averages B_v = (1/V) int grad N_v dV = (1/V) dV/dx_v, the volume V;
/// `points` = 1. dV/dx_v in closed form (Flanagan & Belytschko 1981, Eq. 79; the same as the
/// 2 x 2 x 2 rule on the cofactors of J up to round-off, and like it without an inverse, so
/// valid where a corner of a sheared element has det J <= 0), V = sum_v x_v . dV/dx_v / 3.
/// Inverted when V or det J at the centre is <= 0.
HexGeometry uniform_strain_geometry(const NodeVectors& x);

/// Viscous hourglass control of the uniform-strain element (Flanagan & Belytschko 1981, the
/// orthogonalised base vectors gamma_a = Gamma_a - (Gamma_a . x_w) B_w, a = 1..4; the viscous form
/// of LS-DYNA's hourglass types 1-3): f_v = -k sum_a q_a gamma_av with q_a = sum_w gamma_aw v_w
/// and k = coefficient rho c V^(2/3) / 4. `power` = k sum_a |q_a|^2 >= 0, the rate at which the
/// forces dissipate energy [W].
struct HourglassForces {
  NodeVectors force;  ///< [N]
  double power = 0;   ///< [W]
};
HourglassForces hourglass_forces(const HexGeometry& g, const NodeVectors& x, const NodeVectors& v,
                                 double stiffness);

/// Velocity gradients L_q = sum_v v_v (x) grad N_v at the Gauss points [1/s].
std::array<Tensor3, kPoints> velocity_gradients(const HexGeometry& g, const NodeVectors& v);

/// The rate of deformation D_q = sym(L_q) and the spin W_q = skew(L_q) at the Gauss points
/// [1/s], from the velocity gradients of v. (Formed from a copy of L: written in place,
/// D = 0.5 (D + D^T) reads the half-written D through Eigen's lazy transpose, so D comes out
/// unsymmetric, holding part of the spin; docs/fem.md, "Energy".)
struct PointRates {
  std::array<Tensor3, kPoints> rate, spin;
};
PointRates rates_and_spins(const HexGeometry& g, const NodeVectors& v);

/// Replaces the volumetric part of each rate of deformation by the element's average
/// (1/V) sum_q w_q det J_q tr D_q (mean dilatation). Returns that average [1/s].
double apply_mean_dilatation(const HexGeometry& g, std::array<Tensor3, kPoints>& rate);

/// Internal nodal forces f_v = sum_q w_q det J_q s_q grad N_v + sigma_m dV/dx_v, the work
/// conjugate of the mean-dilatation rate: s_q is the deviator of stress[q] and sigma_m the
/// element's volume-averaged mean stress [N].
NodeVectors internal_forces(const HexGeometry& g, const std::array<Tensor3, kPoints>& stress);

/// Characteristic length V / A_max (LS-DYNA's for solid elements) [m], for the time step.
double characteristic_length(const NodeVectors& x, double volume);

/// Face f in deal.II's numbering (0/1: x = 0/1, 2/3: y = 0/1, 4/5: z = 0/1): its 4 nodes in
/// lexicographic order on the face.
std::array<int, 4> face_nodes(int face);

/// Area vector of a face, 0.5 (x3 - x0) x (x2 - x1), pointing out of the element [m^2].
Vector3 face_area_vector(const NodeVectors& x, int face);

}  // namespace ringfrag::fem
