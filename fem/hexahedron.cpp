#include "fem/hexahedron.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ringfrag::fem {
namespace {

/// Shape functions and their reference derivatives at the Gauss points of [0, 1]^3.
struct ReferenceHex {
  double value[kPoints][kNodes];
  Vector3 derivative[kPoints][kNodes];  ///< dN_v / dxi
  double weight = 1.0 / kPoints;        ///< reference cell volume 1, equal weights

  ReferenceHex() {
    const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
    for (int q = 0; q < kPoints; ++q) {
      const double xi[3] = {g[q & 1], g[(q >> 1) & 1], g[(q >> 2) & 1]};
      for (int v = 0; v < kNodes; ++v) {
        double factor[3], slope[3];
        for (int d = 0; d < 3; ++d) {
          const bool upper = (v >> d) & 1;
          factor[d] = upper ? xi[d] : 1.0 - xi[d];
          slope[d] = upper ? 1.0 : -1.0;
        }
        value[q][v] = factor[0] * factor[1] * factor[2];
        derivative[q][v] =
            Vector3(slope[0] * factor[1] * factor[2], factor[0] * slope[1] * factor[2],
                    factor[0] * factor[1] * slope[2]);
      }
    }
  }
};

const ReferenceHex& reference() {
  static const ReferenceHex r;
  return r;
}

/// sum_v a_v b_v^T, element by element (Eigen's sum of outer products built a temporary matrix
/// per term: about twice as long).
Tensor3 sum_of_outer_products(const std::array<Vector3, kNodes>& a, const Vector3* b) {
  Tensor3 sum;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int v = 0; v < kNodes; ++v) s += a[v][i] * b[v][j];
      sum(i, j) = s;
    }
  }
  return sum;
}

}  // namespace

double shape_value(int point, int node) { return reference().value[point][node]; }

HexGeometry hex_geometry(const NodeVectors& x) {
  const ReferenceHex& ref = reference();
  HexGeometry g;
  for (int q = 0; q < kPoints; ++q) {
    const Tensor3 jacobian = sum_of_outer_products(x, ref.derivative[q]);  // d x_i / d xi_j
    const double det = jacobian.determinant();
    if (!(det > 0)) g.inverted = true;
    const Tensor3 inverse_transpose = jacobian.inverse().transpose();
    for (int v = 0; v < kNodes; ++v)
      g.shape_gradient[q][v] = inverse_transpose * ref.derivative[q][v];
    g.volume_weight[q] = ref.weight * det;
    g.volume += g.volume_weight[q];
  }
  return g;
}

namespace {

/// Flanagan & Belytschko's (1981, Eq. 79) closed form of dV/dx_v for a trilinear hexahedron,
/// their node permutation table in deal.II's numbering: row v lists the nodes that play their
/// nodes 1 ... 8 for node v (their node I is ours {0, 1, 3, 2, 4, 5, 7, 6}[I - 1]).
constexpr int kVolumeStencil[kNodes][kNodes] = {{0, 1, 3, 2, 4, 5, 7, 6}, {1, 3, 2, 0, 5, 7, 6, 4},
                                                {2, 0, 1, 3, 6, 4, 5, 7}, {3, 2, 0, 1, 7, 6, 4, 5},
                                                {4, 6, 7, 5, 0, 2, 3, 1}, {5, 4, 6, 7, 1, 0, 2, 3},
                                                {6, 7, 5, 4, 2, 3, 1, 0}, {7, 5, 4, 6, 3, 1, 0, 2}};

/// 12 dV/dx_av of node v for the component a whose cyclic successors hold the coordinates y
/// and z: Eq. 79 of Flanagan & Belytschko (1981) with p = kVolumeStencil[v] (p[k]: their k + 1).
/// A template, so that the node indices are constants and the 24 evaluations share terms.
template <int v>
double twelve_volume_derivative(const double* y, const double* z) {
  constexpr const int* p = kVolumeStencil[v];
  return y[p[1]] * ((z[p[5]] - z[p[2]]) - (z[p[3]] - z[p[4]])) + y[p[2]] * (z[p[1]] - z[p[3]]) +
         y[p[3]] * ((z[p[2]] - z[p[7]]) - (z[p[4]] - z[p[1]])) +
         y[p[4]] * ((z[p[7]] - z[p[5]]) - (z[p[1]] - z[p[3]])) + y[p[5]] * (z[p[4]] - z[p[1]]) +
         y[p[7]] * (z[p[3]] - z[p[4]]);
}

/// J at the element's centre (dN_v / dxi = +-1/4 per direction), from the coordinates c[d][v].
Tensor3 centre_jacobian(const double (&c)[3][kNodes]) {
  Tensor3 j;
  for (int i = 0; i < 3; ++i) {
    double column[3] = {0, 0, 0};
    for (int v = 0; v < kNodes; ++v) {
      for (int d = 0; d < 3; ++d) column[d] += ((v >> d) & 1 ? 0.25 : -0.25) * c[i][v];
    }
    for (int d = 0; d < 3; ++d) j(i, d) = column[d];
  }
  return j;
}

/// 12 dV/dx_v of every node, from the coordinates c[d][v] (any origin).
template <int... v>
void twelve_volume_derivatives(const double (&c)[3][kNodes],
                               std::array<Vector3, kNodes>& derivative,
                               std::integer_sequence<int, v...>) {
  ((derivative[v] =
        Vector3(twelve_volume_derivative<v>(c[1], c[2]), twelve_volume_derivative<v>(c[2], c[0]),
                twelve_volume_derivative<v>(c[0], c[1]))),
   ...);
}

}  // namespace

HexGeometry uniform_strain_geometry(const NodeVectors& x) {
  // Coordinates relative to node 0 (dV/dx is translation-invariant; the differences keep the
  // round-off at that of the element's size, not of its distance from the origin).
  double c[3][kNodes];
  for (int v = 0; v < kNodes; ++v) {
    for (int d = 0; d < 3; ++d) c[d][v] = x[v][d] - x[0][d];
  }
  HexGeometry g;
  g.points = 1;
  std::array<Vector3, kNodes>& derivative = g.shape_gradient[0];  // 12 dV/dx_v, then / V
  twelve_volume_derivatives(c, derivative, std::make_integer_sequence<int, kNodes>());
  double volume = 0;  // V = sum_v x_v . dV/dx_v / 3 (V is linear in each coordinate's values)
  for (int v = 0; v < kNodes; ++v) {
    for (int d = 0; d < 3; ++d) volume += c[d][v] * derivative[v][d];
  }
  g.volume = volume / 36.0;
  g.inverted = !(g.volume > 0) || !(centre_jacobian(c).determinant() > 0);
  const double scale = 1.0 / (12.0 * g.volume);  // one division, not one per component
  for (int v = 0; v < kNodes; ++v) derivative[v] *= scale;
  g.volume_weight[0] = g.volume;
  return g;
}

namespace {

/// The hourglass base vectors Gamma_a (a = 1 ... 4): the sign products s1 s2, s0 s2, s0 s1 and
/// s0 s1 s2 of node v's corner signs s_d = +-1, which no linear field has.
struct HourglassBase {
  double gamma[4][kNodes];
  constexpr HourglassBase() : gamma() {
    for (int w = 0; w < kNodes; ++w) {
      const double s0 = w & 1 ? 1 : -1, s1 = w & 2 ? 1 : -1, s2 = w & 4 ? 1 : -1;
      gamma[0][w] = s1 * s2;
      gamma[1][w] = s0 * s2;
      gamma[2][w] = s0 * s1;
      gamma[3][w] = s0 * s1 * s2;
    }
  }
};
constexpr HourglassBase kHourglassBase;

}  // namespace

HourglassForces hourglass_forces(const HexGeometry& g, const NodeVectors& x, const NodeVectors& v,
                                 double stiffness) {
  HourglassForces out;
  for (Vector3& f : out.force) f.setZero();
  for (int mode = 0; mode < 4; ++mode) {
    const double* base = kHourglassBase.gamma[mode];
    Vector3 moment = Vector3::Zero();  // sum_w Gamma_w x_w
    for (int w = 0; w < kNodes; ++w) moment += base[w] * x[w];
    std::array<double, kNodes> gamma;
    Vector3 rate = Vector3::Zero();  // q = sum_w gamma_w v_w
    for (int w = 0; w < kNodes; ++w) {
      gamma[w] = base[w] - moment.dot(g.shape_gradient[0][w]);
      rate += gamma[w] * v[w];
    }
    for (int w = 0; w < kNodes; ++w) out.force[w] -= stiffness * gamma[w] * rate;
    out.power += stiffness * rate.squaredNorm();
  }
  return out;
}

std::array<Tensor3, kPoints> velocity_gradients(const HexGeometry& g, const NodeVectors& v) {
  std::array<Tensor3, kPoints> l;
  for (int q = 0; q < g.points; ++q) l[q] = sum_of_outer_products(v, g.shape_gradient[q].data());
  return l;
}

PointRates rates_and_spins(const HexGeometry& g, const NodeVectors& v) {
  const std::array<Tensor3, kPoints> l = velocity_gradients(g, v);
  PointRates r;
  for (int q = 0; q < g.points; ++q) {
    r.rate[q] = 0.5 * (l[q] + l[q].transpose());
    r.spin[q] = 0.5 * (l[q] - l[q].transpose());
  }
  return r;
}

double apply_mean_dilatation(const HexGeometry& g, std::array<Tensor3, kPoints>& rate) {
  double dilatation = 0;
  for (int q = 0; q < g.points; ++q) dilatation += g.volume_weight[q] * rate[q].trace();
  dilatation /= g.volume;
  for (int q = 0; q < g.points; ++q)
    rate[q] += ((dilatation - rate[q].trace()) / 3.0) * Tensor3::Identity();
  return dilatation;
}

NodeVectors internal_forces(const HexGeometry& g, const std::array<Tensor3, kPoints>& stress) {
  double mean_stress = 0;
  for (int q = 0; q < g.points; ++q) mean_stress += g.volume_weight[q] * stress[q].trace() / 3.0;
  mean_stress /= g.volume;
  NodeVectors f;
  for (int v = 0; v < kNodes; ++v) f[v].setZero();
  for (int q = 0; q < g.points; ++q) {
    const Tensor3 s = deviator(stress[q]) + mean_stress * Tensor3::Identity();
    for (int v = 0; v < kNodes; ++v) f[v] += g.volume_weight[q] * (s * g.shape_gradient[q][v]);
  }
  return f;
}

std::array<int, 4> face_nodes(int face) {
  static const std::array<int, 4> nodes[6] = {{0, 2, 4, 6}, {1, 3, 5, 7}, {0, 1, 4, 5},
                                              {2, 3, 6, 7}, {0, 1, 2, 3}, {4, 5, 6, 7}};
  return nodes[face];
}

namespace {

/// Half the cross product of the face's diagonals: its area vector up to the orientation.
Vector3 unoriented_face_area(const NodeVectors& x, int face) {
  const std::array<int, 4> n = face_nodes(face);
  return 0.5 * (x[n[3]] - x[n[0]]).cross(x[n[2]] - x[n[1]]);
}

}  // namespace

Vector3 face_area_vector(const NodeVectors& x, int face) {
  const std::array<int, 4> n = face_nodes(face);
  const Vector3 area = unoriented_face_area(x, face);
  Vector3 element_centre = Vector3::Zero(), face_centre = Vector3::Zero();
  for (int v = 0; v < kNodes; ++v) element_centre += x[v] / kNodes;
  for (int a : n) face_centre += x[a] / 4.0;
  return (face_centre - element_centre).dot(area) >= 0 ? area : Vector3(-area);
}

double characteristic_length(const NodeVectors& x, double volume) {
  double largest_area = 0;  // |face_area_vector|: its orientation does not change the norm
  for (int face = 0; face < 6; ++face)
    largest_area = std::max(largest_area, unoriented_face_area(x, face).norm());
  return volume / largest_area;
}

}  // namespace ringfrag::fem
