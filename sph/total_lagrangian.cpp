// Total-Lagrangian bonds (declared and explained in total_lagrangian.hpp).
#include "sph/total_lagrangian.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace ringfrag::sph {
namespace {

/// Below this smallest singular value of K the bonds left around a particle no longer span the
/// space (K ~ I inside; the continuum values are 1/2 normal to a flat free surface, 1/4 at an
/// edge, 1/8 at a corner of a cube; the discrete sums are larger).
constexpr double kDetachedCorrection = 0.02;

/// Below this smallest stretch of F a particle's bonds no longer describe a body (the ring's
/// wall thins to about half; a particle compressed fivefold is an artefact of the corner flow):
/// it is cut out, as the FE erodes an inverted element. Its time step would otherwise set the
/// run's (h0 lambda_min: 1.6 ns at 87 us in the 1:1 ring against 40 ns updated-Lagrangian).
constexpr double kTornStretch = 0.2;

/// The rest of the particle's margin on its longest bond in the search radius: the radius is
/// half the longest bond times this, so a bond is found again after it stretches by up to 5 %
/// within one step (far more than a step's strain).
constexpr double kReachMargin = 1.05;

template <int dim>
Vec<dim> difference(const double* x, std::size_t a, std::size_t b) {  // x_b - x_a
  Vec<dim> d;
  for (int i = 0; i < dim; ++i) d[i] = x[dim * b + i] - x[dim * a + i];
  return d;
}

/// The dim x dim block of a 3x3 tensor; a dim x dim matrix padded to 3x3 with the identity.
template <int dim>
Eigen::Matrix<double, dim, dim> block(const Tensor3& t) {
  return t.template topLeftCorner<dim, dim>();
}
template <int dim>
Tensor3 padded(const Eigen::Matrix<double, dim, dim>& m) {
  Tensor3 t = Tensor3::Identity();
  t.template topLeftCorner<dim, dim>() = m;
  return t;
}

}  // namespace

template <int dim>
void BondNetwork<dim>::build(const Particles<dim>& p, const NeighbourSearch<dim>& search,
                             const float* gradient_factor, std::size_t first_boundary_ghost,
                             const Kernel<dim>& kernel, const CrackSurface<dim>* cracks) {
  const std::size_t n = p.n_real;
  // Entry k of a's list: a bond, another pair within the kernel support, or neither (the lists
  // reach further than the kernel for a particle with stretched bonds: a pair beyond 2 h_ab adds
  // nothing to Eq. 1's sums but its approach rate to the time step).
  enum class Pair { bond, other, beyond };
  // Only a particle near a failed one can have a cut bond (most have none: skip the test).
  std::vector<std::uint8_t> near_crack(n, 0);
  if (cracks != nullptr && !cracks->empty()) {
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t a = 0; a < n; ++a) {
      const double reach = 2.0 * p.reference_smoothing_length[a];
      near_crack[a] = p.bonded[a] && cracks->near(p.initial_position[a], reach);
    }
  }
  const auto classify = [&](std::size_t a, std::size_t k) {
    const std::size_t b = search[k];
    if (b < first_boundary_ghost && bonded_pair(p, a, b, near_crack[a] ? cracks : nullptr)) {
      return Pair::bond;
    }
    const double support = p.smoothing_length[a] + p.smoothing_length[b];
    const double r2 = squared_distance<dim>(p.position[a].data(), p.position[b].data());
    return r2 < support * support ? Pair::other : Pair::beyond;
  };
  bond_offset_.assign(n + 1, 0);
  other_offset_.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) {
    if (!p.active[a] || !p.bonded[a]) continue;
    for (std::size_t k = search.begin(a); k < search.end(a); ++k) {
      const Pair kind = classify(a, k);
      if (kind == Pair::bond) ++bond_offset_[a + 1];
      if (kind == Pair::other) ++other_offset_[a + 1];
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    bond_offset_[a + 1] += bond_offset_[a];
    other_offset_[a + 1] += other_offset_[a];
  }
  resize_keeping(bonds_, bond_offset_[n]);
  resize_keeping(other_neighbour_, other_offset_[n]);
  resize_keeping(other_gradient_factor_, other_offset_[n]);
  correction_inverse_.assign(n, Tensor3::Identity());
  detached_.assign(n, 0);
  const double* volume = p.reference_volume.data();
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) {
    if (!p.active[a] || !p.bonded[a]) continue;
    std::size_t kb = bond_offset_[a], ko = other_offset_[a];
    Eigen::Matrix<double, dim, dim> correction = Eigen::Matrix<double, dim, dim>::Zero();
    for (std::size_t k = search.begin(a); k < search.end(a); ++k) {
      const std::uint32_t b = search[k];
      const Pair kind = classify(a, k);
      if (kind == Pair::beyond) continue;
      if (kind == Pair::other) {
        other_neighbour_[ko] = b;
        other_gradient_factor_[ko++] = gradient_factor[k];
        continue;
      }
      Bond<dim>& bond = bonds_[kb++];
      const Vec<dim> reference = p.initial_position[b] - p.initial_position[a];  // X_b - X_a
      const double r2 = reference.squaredNorm();
      const double h0 = 0.5 * (p.reference_smoothing_length[a] + p.reference_smoothing_length[b]);
      double factor = 0;
      kernel.gradient_factors(1, &r2, &h0, &factor);  // (dW/dr)/r at |X_ab|, h0_ab
      bond.other = b;
      bond.gradient = -factor * reference;  // grad_{X_a} W = factor (X_a - X_b)
      bond.hourglass_weight = kernel.value(std::sqrt(r2), h0) / std::max(r2, 1e-300);
      correction += volume[b] * reference * bond.gradient.transpose();
    }
    if (smallest_stretch(padded<dim>(correction)) > kDetachedCorrection) {
      correction_inverse_[a] = padded<dim>(correction.inverse());
    } else {
      detached_[a] = 1;
    }
  }
}

template <int dim>
PairInputs<dim> BondNetwork<dim>::others(PairInputs<dim> in) const {
  in.neighbour = other_neighbour_.data();
  in.gradient_factor = other_gradient_factor_.data();
  return in;
}

template <int dim>
BondRates bond_rates(const PairInputs<dim>& in, const Particles<dim>& p,
                     const BondNetwork<dim>& bonds, std::size_t a) {
  using Matrix = Eigen::Matrix<double, dim, dim>;
  Matrix place = Matrix::Zero(), motion = Matrix::Zero();
  BondRates r;
  double longest2 = 0;
  for (std::size_t k = bonds.bonds_begin(a); k < bonds.bonds_end(a); ++k) {
    const Bond<dim>& bond = bonds.bond(k);
    const std::size_t b = bond.other;
    const Vec<dim> x_ab = difference<dim>(in.position, a, b),
                   v_ab = difference<dim>(in.velocity, a, b);
    const double volume = p.reference_volume[b];
    place += volume * x_ab * bond.gradient.transpose();
    motion += volume * v_ab * bond.gradient.transpose();
    longest2 = std::max(longest2, squared_norm<dim>(x_ab.data()));
  }
  const Matrix correction_inverse = block<dim>(bonds.correction_inverse(a));
  const Matrix f = place * correction_inverse;
  const double det = f.determinant();
  r.longest_bond = std::sqrt(longest2);
  r.deformation_gradient = padded<dim>(f);
  if (!(det > 0) || smallest_stretch(r.deformation_gradient) < kTornStretch) {
    r.torn = true;
    return r;
  }
  r.velocity_gradient.template topLeftCorner<dim, dim>() =
      motion * correction_inverse * f.inverse();
  return r;
}

template <int dim>
double bond_work(const PairInputs<dim>& in, const Particles<dim>& p, const BondNetwork<dim>& bonds,
                 std::size_t a) {
  using Matrix = Eigen::Matrix<double, dim, dim>;
  Matrix motion = Matrix::Zero();
  for (std::size_t k = bonds.bonds_begin(a); k < bonds.bonds_end(a); ++k) {
    const Bond<dim>& bond = bonds.bond(k);
    motion += p.reference_volume[bond.other] * difference<dim>(in.velocity, a, bond.other) *
              bond.gradient.transpose();
  }
  const double inverse_reference_density = p.reference_volume[a] / p.mass[a];
  return block<dim>(p.bond_stress[a]).cwiseProduct(motion).sum() * inverse_reference_density;
}

template <int dim>
BondAccelerations<dim> bond_accelerations(const PairInputs<dim>& in, const Particles<dim>& p,
                                          const BondNetwork<dim>& bonds, std::size_t a,
                                          double hourglass_coefficient) {
  using Matrix = Eigen::Matrix<double, dim, dim>;
  BondAccelerations<dim> out;
  const Matrix stress_a = block<dim>(p.bond_stress[a]);
  const Matrix f_a = block<dim>(p.deformation_gradient[a]);
  const double modulus_a = in.density[a] * in.sound_speed[a] * in.sound_speed[a];
  const double volume_a = p.reference_volume[a], inverse_mass = 1.0 / in.mass[a];
  for (std::size_t k = bonds.bonds_begin(a); k < bonds.bonds_end(a); ++k) {
    const Bond<dim>& bond = bonds.bond(k);
    const std::size_t b = bond.other;
    const double volume_b = p.reference_volume[b];
    const Vec<dim> x_ab = difference<dim>(in.position, a, b);
    const double r2 = squared_norm<dim>(x_ab.data());  // the selection's sum: x_ab = -(x_a - x_b)
    // m_a dv_a/dt = V0_a V0_b (P_a K_a^-T + P_b K_b^-T) g_ab
    out.stress += (volume_a * volume_b * inverse_mass) *
                  ((stress_a + block<dim>(p.bond_stress[b])) * bond.gradient);
    if (hourglass_coefficient > 0 && r2 > 0) {
      const double length = std::sqrt(r2);
      const Vec<dim> direction = x_ab / length;
      const Vec<dim> reference = p.initial_position[b] - p.initial_position[a];
      const Matrix f_b = block<dim>(p.deformation_gradient[b]);
      const double error = ((f_a + f_b) * reference - 2.0 * x_ab).dot(direction);
      const double modulus =
          0.5 * (modulus_a + in.density[b] * in.sound_speed[b] * in.sound_speed[b]);
      out.hourglass -= (0.5 * hourglass_coefficient * volume_a * volume_b * bond.hourglass_weight *
                        modulus * error * inverse_mass) *
                       direction;
    }
  }
  return out;
}

Tensor3 bond_stress_of(const Tensor3& cauchy_stress, const Tensor3& deformation_gradient,
                       const Tensor3& correction_inverse) {
  const Tensor3 inverse_transpose = deformation_gradient.inverse().transpose();
  return deformation_gradient.determinant() * cauchy_stress * inverse_transpose *
         correction_inverse.transpose();
}

double smallest_stretch(const Tensor3& deformation_gradient) {
  Eigen::SelfAdjointEigenSolver<Tensor3> solver;
  solver.computeDirect(deformation_gradient.transpose() * deformation_gradient,
                       Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(solver.eigenvalues()[0], 0.0));
}

double bulk_viscosity(double density, double length, double sound_speed, double divergence,
                      double linear, double quadratic) {
  if (!(divergence < 0)) return 0.0;
  return density * length *
         (quadratic * length * divergence * divergence - linear * sound_speed * divergence);
}

double bond_search_radius(double longest_bond) { return 0.5 * kReachMargin * longest_bond; }

#define RINGFRAG_BONDS(dim)                                                                \
  template class BondNetwork<dim>;                                                         \
  template BondRates bond_rates(const PairInputs<dim>&, const Particles<dim>&,             \
                                const BondNetwork<dim>&, std::size_t);                     \
  template double bond_work(const PairInputs<dim>&, const Particles<dim>&,                 \
                            const BondNetwork<dim>&, std::size_t);                         \
  template BondAccelerations<dim> bond_accelerations(                                      \
      const PairInputs<dim>&, const Particles<dim>&, const BondNetwork<dim>&, std::size_t, \
      double);
RINGFRAG_BONDS(1)
RINGFRAG_BONDS(2)
RINGFRAG_BONDS(3)
#undef RINGFRAG_BONDS

}  // namespace ringfrag::sph
