// The Q1 hexahedron with mean dilatation (fem/hexahedron.hpp) against exact kinematics:
// patch tests (a linear velocity field is reproduced exactly on a distorted element), the
// traction of a uniform stress, the work conjugacy of the mean-dilatation forces, and volumes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fem/hexahedron.hpp"
#include "fem/mesh.hpp"

namespace ringfrag::fem {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The unit cube's corners in deal.II's order, scaled by `size`.
NodeVectors cube(double size = 1.0) {
  NodeVectors x;
  for (int v = 0; v < kNodes; ++v) x[v] = size * Vector3(v & 1, (v >> 1) & 1, (v >> 2) & 1);
  return x;
}

/// A strongly distorted (but not inverted) element.
NodeVectors distorted() {
  NodeVectors x = cube();
  const double shift[8][3] = {{0.10, -0.05, 0.02}, {0.20, 0.10, -0.10}, {-0.10, 0.15, 0.05},
                              {0.05, 0.30, 0.10},  {0.00, 0.10, 0.20},  {0.15, -0.10, 0.30},
                              {-0.20, 0.05, 0.10}, {0.25, 0.20, 0.40}};
  for (int v = 0; v < kNodes; ++v) x[v] += Vector3(shift[v][0], shift[v][1], shift[v][2]);
  return x;
}

/// A linear velocity field v = L x + v0 and its gradient L, at the nodes x.
struct LinearField {
  Tensor3 gradient;
  NodeVectors velocity;
  explicit LinearField(const NodeVectors& x) {
    gradient << 1.0, -2.0, 0.5, 3.0, 0.25, -1.0, 0.75, 2.0, -0.5;
    for (int a = 0; a < kNodes; ++a) velocity[a] = gradient * x[a] + Vector3(4, 5, 6);
  }
};

TEST(Hexahedron, LinearVelocityFieldGivesItsGradientAtEveryPoint) {
  const NodeVectors x = distorted();
  const LinearField field(x);
  const Tensor3& gradient = field.gradient;
  const NodeVectors& v = field.velocity;
  const HexGeometry g = hex_geometry(x);
  ASSERT_FALSE(g.inverted);
  for (const Tensor3& l : velocity_gradients(g, v)) EXPECT_LT((l - gradient).norm(), 1e-12);
}

TEST(Hexahedron, VolumeOfAParallelepipedIsTheTripleProduct) {
  const Vector3 a(2, 0.5, 0), b(0.3, 1.5, 0.2), c(0.1, -0.4, 3);
  NodeVectors x;
  for (int v = 0; v < kNodes; ++v) x[v] = (v & 1) * a + ((v >> 1) & 1) * b + ((v >> 2) & 1) * c;
  EXPECT_NEAR(hex_geometry(x).volume, a.cross(b).dot(c), 1e-12);
}

TEST(Hexahedron, UniformStressGivesTheTractionOnEachFace) {
  // Internal force of a uniform sigma on the nodes of the face x = 2 (area 2 x 3 of a
  // 2 x 2 x 3 box): sum f = sigma n A with n = e_x.
  NodeVectors x;
  for (int v = 0; v < kNodes; ++v)
    x[v] = Vector3(2.0 * (v & 1), 2.0 * ((v >> 1) & 1), 3.0 * (v >> 2));
  Tensor3 sigma;
  sigma << 5, 1, 2, 1, -3, 0.5, 2, 0.5, 7;
  std::array<Tensor3, kPoints> stress;
  stress.fill(sigma);
  const NodeVectors f = internal_forces(hex_geometry(x), stress);
  Vector3 face = Vector3::Zero(), total = Vector3::Zero();
  for (int v = 0; v < kNodes; ++v) {
    total += f[v];
    if (v & 1) face += f[v];
  }
  EXPECT_LT(total.norm(), 1e-12);
  EXPECT_LT((face - sigma * Vector3(6, 0, 0)).norm(), 1e-12);
}

TEST(Hexahedron, RigidRotationHasNoRateOfDeformationAndItsAngularVelocityAsSpin) {
  // v = omega x x + v0 on a distorted element: D = 0 and W = [omega]_x, W_ij = -eps_ijk omega_k,
  // at every point. (Formed in place, D = 0.5 (D + D^T) gave D_ij = W_ij / 2 for i < j.)
  const NodeVectors x = distorted();
  const Vector3 omega(3.0, -2.0, 5.0);
  NodeVectors v;
  for (int a = 0; a < kNodes; ++a) v[a] = omega.cross(x[a]) + Vector3(1, 2, 3);
  Tensor3 spin;
  spin << 0, -omega[2], omega[1], omega[2], 0, -omega[0], -omega[1], omega[0], 0;
  const PointRates r = rates_and_spins(hex_geometry(x), v);
  for (int q = 0; q < kPoints; ++q) {
    EXPECT_LT(r.rate[q].norm(), 1e-12);
    EXPECT_LT((r.spin[q] - spin).norm(), 1e-12);
  }
}

TEST(Hexahedron, RateAndSpinAreTheSymmetricAndSkewPartsOfTheGradient) {
  const NodeVectors x = distorted();
  const LinearField field(x);
  const Tensor3& l = field.gradient;
  const PointRates r = rates_and_spins(hex_geometry(x), field.velocity);
  for (int q = 0; q < kPoints; ++q) {
    EXPECT_EQ((r.rate[q] - r.rate[q].transpose()).norm(), 0.0);
    EXPECT_EQ((r.spin[q] + r.spin[q].transpose()).norm(), 0.0);
    EXPECT_LT((r.rate[q] - 0.5 * (l + l.transpose())).norm(), 1e-12);
    EXPECT_LT((r.spin[q] - 0.5 * (l - l.transpose())).norm(), 1e-12);
  }
}

TEST(Hexahedron, MeanDilatationRateIsTheVolumeRateAndItsForcesAreItsWorkConjugate) {
  const NodeVectors x = distorted();
  NodeVectors v;
  for (int a = 0; a < kNodes; ++a)  // a non-linear field: the trace differs between points
    v[a] = Vector3(std::sin(1.0 + a), std::cos(2.0 * a), 0.3 * a * a - 1.0);
  const HexGeometry g = hex_geometry(x);
  std::array<Tensor3, kPoints> rate = rates_and_spins(g, v).rate;  // as the model forms it
  const double dilatation = apply_mean_dilatation(g, rate);
  // dV/dt by finite differences of the volume along the nodal velocities.
  const double eps = 1e-7;
  NodeVectors ahead = x, behind = x;
  for (int a = 0; a < kNodes; ++a) {
    ahead[a] += eps * v[a];
    behind[a] -= eps * v[a];
  }
  const double volume_rate = (hex_geometry(ahead).volume - hex_geometry(behind).volume) / (2 * eps);
  EXPECT_NEAR(dilatation, volume_rate / g.volume, 1e-6 * std::fabs(dilatation) + 1e-9);
  for (const Tensor3& d : rate) EXPECT_NEAR(d.trace(), dilatation, 1e-12);
  // Stress power: sum_v f_v . v_v = sum_q w_q det J_q sigma_q : D_bar_q for any stresses.
  std::array<Tensor3, kPoints> stress;
  for (int q = 0; q < kPoints; ++q) {
    stress[q] << 1 + q, 0.5, -0.2 * q, 0.5, 2 - q, 0.1, -0.2 * q, 0.1, 0.3 * q * q;
  }
  const NodeVectors f = internal_forces(g, stress);
  double nodal = 0;
  for (int a = 0; a < kNodes; ++a) nodal += f[a].dot(v[a]);
  // sigma : D_bar uses the element's mean stress on the averaged volumetric part.
  double mean_stress = 0;
  for (int q = 0; q < kPoints; ++q) mean_stress += g.volume_weight[q] * stress[q].trace() / 3.0;
  double deviatoric = 0;
  for (int q = 0; q < kPoints; ++q)
    deviatoric += g.volume_weight[q] * contract(deviator(stress[q]), rate[q]);
  EXPECT_NEAR(nodal, deviatoric + mean_stress * dilatation, 1e-10 * std::fabs(nodal));
  // ... which is the stress power the model books in the internal energy, sum_q w_q det J_q
  // sigma_q : D_bar_q, with the points' own mean stresses.
  double booked = 0;
  for (int q = 0; q < kPoints; ++q) booked += g.volume_weight[q] * contract(stress[q], rate[q]);
  EXPECT_NEAR(nodal, booked, 1e-10 * std::fabs(nodal));
}

TEST(Hexahedron, CharacteristicLengthAndFaceAreaOfACube) {
  const NodeVectors x = cube(2.0);
  EXPECT_NEAR(characteristic_length(x, hex_geometry(x).volume), 2.0, 1e-12);
  const Vector3 outward[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  for (int f = 0; f < 6; ++f) EXPECT_LT((face_area_vector(x, f) - 4.0 * outward[f]).norm(), 1e-12);
}

TEST(Hexahedron, InvertedElementIsFlagged) {
  NodeVectors x = cube();
  std::swap(x[0], x[1]);
  std::swap(x[2], x[3]);
  std::swap(x[4], x[5]);
  std::swap(x[6], x[7]);
  EXPECT_TRUE(hex_geometry(x).inverted);
}

// The uniform-strain (one-point) element of Flanagan & Belytschko (1981).

TEST(UniformStrainHexahedron, MeanGradientIsTheVolumeDerivativeOverTheVolume) {
  // B_v = (1/V) int grad N_v dV = (1/V) dV/dx_v, checked against finite differences of the
  // 8-point volume (exact for a trilinear element).
  const NodeVectors x = distorted();
  const HexGeometry g = uniform_strain_geometry(x);
  ASSERT_FALSE(g.inverted);
  EXPECT_EQ(g.points, 1);
  EXPECT_NEAR(g.volume, hex_geometry(x).volume, 1e-12);
  const double eps = 1e-7;
  for (int v = 0; v < kNodes; ++v) {
    for (int d = 0; d < 3; ++d) {
      NodeVectors ahead = x, behind = x;
      ahead[v][d] += eps;
      behind[v][d] -= eps;
      const double derivative =
          (hex_geometry(ahead).volume - hex_geometry(behind).volume) / (2 * eps);
      EXPECT_NEAR(g.shape_gradient[0][v][d], derivative / g.volume, 1e-7);
    }
  }
}

/// int grad N_v dV by the 2 x 2 x 2 Gauss rule on the cofactors of J (exact for a trilinear
/// element): the reference for the closed form.
std::array<Vector3, kNodes> cofactor_rule_integral(const NodeVectors& x) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  std::array<Vector3, kNodes> integral;
  for (Vector3& i : integral) i.setZero();
  for (int q = 0; q < kPoints; ++q) {
    const double xi[3] = {g[q & 1], g[(q >> 1) & 1], g[(q >> 2) & 1]};
    std::array<Vector3, kNodes> slope;  // dN_v / dxi
    Tensor3 jacobian = Tensor3::Zero();
    for (int v = 0; v < kNodes; ++v) {
      Vector3 factor, sign;
      for (int d = 0; d < 3; ++d) {
        factor[d] = (v >> d) & 1 ? xi[d] : 1.0 - xi[d];
        sign[d] = (v >> d) & 1 ? 1.0 : -1.0;
      }
      slope[v] = Vector3(sign[0] * factor[1] * factor[2], factor[0] * sign[1] * factor[2],
                         factor[0] * factor[1] * sign[2]);
      jacobian += x[v] * slope[v].transpose();
    }
    Tensor3 cofactor;
    for (int k = 0; k < 3; ++k)
      cofactor.col(k) = jacobian.col((k + 1) % 3).cross(jacobian.col((k + 2) % 3));
    for (int v = 0; v < kNodes; ++v) integral[v] += (cofactor * slope[v]) / kPoints;
  }
  return integral;
}

TEST(UniformStrainHexahedron, ClosedFormGradientIsTheCofactorRulesUpToRoundOff) {
  // Flanagan & Belytschko's Eq. 79 against the 2 x 2 x 2 rule, on distorted elements of the
  // ring's size (0.75 mm) at the ring's radius (20 mm) and on the unit-size one.
  std::vector<NodeVectors> elements = {distorted()};
  for (int k = 0; k < 4; ++k) {
    NodeVectors x = distorted();
    for (int v = 0; v < kNodes; ++v) {
      const Vector3 wobble(std::sin(3.0 * v + k), std::cos(5.0 * v - k), std::sin(7.0 * v * k));
      x[v] = Vector3(20e-3, -3e-3 * k, 1e-3) + 0.75e-3 * (x[v] + 0.1 * wobble);
    }
    elements.push_back(x);
  }
  for (const NodeVectors& x : elements) {
    const HexGeometry g = uniform_strain_geometry(x);
    ASSERT_FALSE(g.inverted);
    const double volume = hex_geometry(x).volume;
    EXPECT_NEAR(g.volume, volume, 1e-13 * volume);
    const std::array<Vector3, kNodes> integral = cofactor_rule_integral(x);
    double scale = 0;
    for (const Vector3& i : integral) scale = std::max(scale, i.norm());
    for (int v = 0; v < kNodes; ++v)
      EXPECT_LT((g.volume * g.shape_gradient[0][v] - integral[v]).norm(), 1e-13 * scale);
  }
}

TEST(UniformStrainHexahedron, LinearVelocityFieldIsExactAndRaisesNoHourglassForce) {
  const NodeVectors x = distorted();
  const LinearField field(x);
  const HexGeometry g = uniform_strain_geometry(x);
  EXPECT_LT((velocity_gradients(g, field.velocity)[0] - field.gradient).norm(), 1e-12);
  const HourglassForces h = hourglass_forces(g, x, field.velocity, 1.0);
  for (const Vector3& f : h.force) EXPECT_LT(f.norm(), 1e-12);
  EXPECT_LT(h.power, 1e-20);
}

TEST(UniformStrainHexahedron, HourglassModeIsResistedAndTheForcesOnlyDissipate) {
  // The x-velocity pattern s1 s2 (an hourglass mode of the cube: zero at the centre point).
  const NodeVectors x = cube(2.0);
  NodeVectors v;
  for (int a = 0; a < kNodes; ++a) {
    const double s1 = a & 2 ? 1 : -1, s2 = a & 4 ? 1 : -1;
    v[a] = Vector3(s1 * s2, 0, 0);
  }
  const HexGeometry g = uniform_strain_geometry(x);
  EXPECT_LT(velocity_gradients(g, v)[0].norm(), 1e-12);  // the one point does not see it
  const HourglassForces h = hourglass_forces(g, x, v, 0.5);
  double power = 0;
  Vector3 total = Vector3::Zero();
  for (int a = 0; a < kNodes; ++a) {
    power -= h.force[a].dot(v[a]);
    total += h.force[a];
  }
  EXPECT_LT(total.norm(), 1e-12);           // no net force (momentum)
  EXPECT_NEAR(power, h.power, 1e-12);       // the power it reports is the work it takes
  EXPECT_NEAR(h.power, 0.5 * 8 * 8, 1e-9);  // k |q|^2, q = sum Gamma_v v_v = 8 e_x
}

TEST(UniformStrainHexahedron, ShearedCornerWithNegativeGaussJacobianIsNotInverted) {
  // A corner pulled across its neighbours (the extruded bore corner of docs/fem.md): det J < 0
  // at the Gauss point next to it, but a positive volume and centre Jacobian.
  NodeVectors x = cube();
  x[0] = Vector3(0.9, 0.9, 0.9);
  EXPECT_TRUE(hex_geometry(x).inverted);
  const HexGeometry g = uniform_strain_geometry(x);
  EXPECT_FALSE(g.inverted);
  EXPECT_GT(g.volume, 0.0);
}

double mesh_volume(const MeshData& mesh) {
  double volume = 0;
  for (const auto& cell : mesh.cells) {
    NodeVectors x;
    for (int v = 0; v < kNodes; ++v) x[v] = mesh.vertices[cell[v]];
    const HexGeometry g = hex_geometry(x);
    EXPECT_FALSE(g.inverted);
    volume += g.volume;
  }
  return volume;
}

TEST(Mesh, RingVolumeIsTheFacetedAnnulus) {
  const double ri = 19.05e-3, ro = 28.6e-3, h = 9.5e-3;
  const MeshData mesh = ring_mesh(ri, ro, h, 1.5e-3);
  const int n_theta = static_cast<int>(std::lround(kPi * (ri + ro) / 1.5e-3));  // 100
  // A polygon of n sides inscribed in radius r has area (n / 2) r^2 sin(2 pi / n).
  const double exact = 0.5 * n_theta * std::sin(2 * kPi / n_theta) * (ro * ro - ri * ri) * h;
  EXPECT_NEAR(mesh_volume(mesh), exact, 1e-12 * exact);
  EXPECT_EQ(mesh.cells.size(), std::size_t(n_theta * 6 * 6));
  // The seam at theta = 0 is closed: vertices = n_theta (n_r + 1)(n_z + 1).
  EXPECT_EQ(mesh.vertices.size(), std::size_t(n_theta * 7 * 7));
}

TEST(Mesh, BarVolumeIsTheFacetedCylinder) {
  // The O-grid's rim is a polygon of 4 n sides on the circle, n = round(R / h) the core's cells
  // a side (here 6): area (4 n / 2) R^2 sin(2 pi / (4 n)).
  const double radius = 3.81e-3, length = 25.4e-3, h = 0.6e-3;
  const int sides = 4 * static_cast<int>(std::lround(radius / h));
  const double exact = 0.5 * sides * std::sin(2 * kPi / sides) * radius * radius * length;
  EXPECT_NEAR(mesh_volume(bar_mesh(radius, length, h)), exact, 1e-12 * exact);
}

}  // namespace
}  // namespace ringfrag::fem
