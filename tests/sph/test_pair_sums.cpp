// The vectorised pair sums of Eq. 1 (sph/pair_sums.hpp) against analytic properties:
// a linear velocity field gives its exact gradient through the corrected sums, the symmetric
// momentum equation conserves momentum, and the uniform-fluid sums agree with the general ones
// (the stress power up to its trace, all that a fluid's isotropic stress contracts with).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>
#include <vector>

#include "sph/kernel.hpp"
#include "sph/pair_sums.hpp"
#include "sph/surface_correction.hpp"

namespace ringfrag::sph {
namespace {

/// A small 3D particle cloud with every per-particle array of PairInputs and a brute-force
/// neighbour list (support 2 h_ab = h_a + h_b).
struct Cloud {
  static constexpr int dim = 3;
  std::vector<double> position, velocity, mass, density, smoothing, sound_speed, volume, alpha,
      beta, flag, stress_over_rho2, pressure_over_rho2;
  std::vector<int> material;
  std::vector<std::size_t> begin, end;
  std::vector<std::uint32_t> neighbour;
  std::vector<float> gradient_factor;  // as the solver keeps them

  std::size_t size() const { return mass.size(); }

  void add(const Eigen::Vector3d& x, const Eigen::Vector3d& v, double m, double rho, double h,
           double pressure) {
    for (int d = 0; d < dim; ++d) {
      position.push_back(x[d]);
      velocity.push_back(v[d]);
    }
    mass.push_back(m);
    density.push_back(rho);
    smoothing.push_back(h);
    sound_speed.push_back(5000);
    volume.push_back(m / rho);
    alpha.push_back(1.5);
    beta.push_back(2.0);
    flag.push_back(0);
    material.push_back(0);
    const double inverse_rho2 = 1.0 / (rho * rho);
    for (int i = 0; i < 9; ++i)
      stress_over_rho2.push_back(i % 4 == 0 ? -pressure * inverse_rho2 : 0);
    pressure_over_rho2.push_back(pressure * inverse_rho2);
  }

  Eigen::Vector3d x(std::size_t a) const { return Eigen::Vector3d::Map(&position[3 * a]); }

  void find_neighbours() {
    const Kernel<dim> kernel(KernelType::cubic_spline);
    for (std::size_t a = 0; a < size(); ++a) {
      begin.push_back(neighbour.size());
      for (std::size_t b = 0; b < size(); ++b) {
        const double r2 = (x(a) - x(b)).squaredNorm();
        const double support = smoothing[a] + smoothing[b];
        if (b == a || r2 >= support * support) continue;
        neighbour.push_back(static_cast<std::uint32_t>(b));
        gradient_factor.push_back(
            kernel.gradient_factor(std::sqrt(r2), 0.5 * (smoothing[a] + smoothing[b])));
      }
      end.push_back(neighbour.size());
    }
  }

  PairInputs<dim> inputs() const {
    PairInputs<dim> in;
    in.position = position.data();
    in.velocity = velocity.data();
    in.mass = mass.data();
    in.density = density.data();
    in.smoothing_length = smoothing.data();
    in.sound_speed = sound_speed.data();
    in.volume = volume.data();
    in.viscosity_linear = alpha.data();
    in.viscosity_quadratic = beta.data();
    in.material = material.data();
    in.artificial_stress_flag = flag.data();
    in.stress_over_rho2 = stress_over_rho2.data();
    in.pressure_over_rho2 = pressure_over_rho2.data();
    in.artificial_stress = artificial_stress.data();
    in.kernel = KernelType::cubic_spline;
    in.particle_spacing = spacing;
    in.neighbour = neighbour.data();
    in.gradient_factor = gradient_factor.data();
    if (!reconstruction.empty()) {
      in.viscosity_reconstruction = reconstruction.data();
      in.velocity_gradient = velocity_gradient.data();
    }
    return in;
  }

  /// The viscosity reconstruction on every particle, each with velocity gradient L.
  void reconstruct_viscosity(const Eigen::Matrix3d& L) {
    reconstruction.assign(size(), 1.0);
    velocity_gradient.clear();
    for (std::size_t a = 0; a < size(); ++a)
      for (int i = 0; i < 9; ++i) velocity_gradient.push_back(L(i));
  }

  /// Random symmetric R (Pa m^6/kg^2 scale of 0.3 sigma / rho^2) on every other particle.
  void add_artificial_stress(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    artificial_stress.assign(9 * size(), 0.0);
    for (std::size_t a = 0; a < size(); a += 2) {
      Eigen::Matrix3d r;
      for (int i = 0; i < 9; ++i) r(i) = u(rng);
      r = 0.3 * 1e9 / (7800.0 * 7800.0) * (r + r.transpose());
      Eigen::Matrix3d::Map(&artificial_stress[9 * a]) = r;
      flag[a] = 1;
    }
  }

  double spacing = 1e-3;
  std::vector<double> artificial_stress = std::vector<double>(9 * 1000, 0.0);
  std::vector<double> reconstruction, velocity_gradient;  // empty: Monaghan's viscosity
};

/// A jittered cubic lattice of n^3 particles of spacing dx, h = 1.2 dx, v = G x.
Cloud lattice(int n, const Eigen::Matrix3d& velocity_gradient, unsigned seed) {
  Cloud c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05), u(0.9, 1.1);
  const double dx = 1e-3;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d x =
            dx * Eigen::Vector3d(i + jitter(rng), j + jitter(rng), k + jitter(rng));
        const double rho = 7800 * u(rng);
        c.add(x, velocity_gradient * x, rho * dx * dx * dx, rho, 1.2 * dx * u(rng), 1e9 * u(rng));
      }
  c.find_neighbours();
  c.artificial_stress.assign(9 * c.size(), 0.0);
  return c;
}

TEST(PairSums, CorrectedSumsGiveTheExactGradientOfALinearVelocityField) {
  Eigen::Matrix3d G;
  G << 1e4, -2e3, 5e2, 3e3, -7e3, 1e3, -4e2, 6e2, 2e4;  // [1/s]
  const Cloud c = lattice(9, G, 3);
  const PairInputs<3> in = c.inputs();
  // L = [sum V_b (v_b - v_a) (x) grad W] M^-1 with M = sum V_b (x_b - x_a) (x) grad W:
  // for v = G x the first sum is G M, so L = G exactly, at any particle (here one near the
  // middle and one on a corner, whose support is one eighth full).
  for (std::size_t a : {std::size_t(4 * 81 + 4 * 9 + 4), std::size_t(0)}) {
    const RateSums<3> s = rate_sums<3, true>(in, a, c.begin[a], c.end[a]);
    const Eigen::Matrix3d velocity_sum = Eigen::Matrix3d::Map(&s.velocity_sum[0][0]).transpose();
    const Eigen::Matrix3d moment = Eigen::Matrix3d::Map(&s.moment[0][0]).transpose();
    const Eigen::Matrix3d L = velocity_sum * moment.inverse();
    EXPECT_LT((L - G).norm(), 1e-9 * G.norm()) << "particle " << a << "\n" << L;
    // The divergence sum is the uncorrected trace: within a few per cent of tr G inside.
    if (a != 0) {
      EXPECT_NEAR(s.divergence, G.trace(), 0.05 * G.norm());
    }
  }
}

TEST(PairSums, UncorrectedDivergenceDilatesAFaceParticleInAnIsochoricFlow) {
  // The expanding ring's flow: stretch along the face (hoop), thinning across it, tr G = 0.
  // A particle of the face layer has half a kernel normal to the face (M_zz ~ 0.5) and ~ 0.8
  // along it, so Eq. 1's uncorrected divergence, tr(G M), is ~ (0.8 - 0.4 - 0.25) 1e4 > 0: the
  // face reads a dilatation and goes into hydrostatic tension (docs/sph.md, "The end faces").
  // The corrected divergence tr(G M M^-1) is exactly 0 (`divergence correction`).
  const Eigen::Matrix3d G = Eigen::Vector3d(1e4, -0.5e4, -0.5e4).asDiagonal();  // [1/s]
  const Cloud c = lattice(9, G, 5);
  const PairInputs<3> in = c.inputs();
  const std::size_t face = 4 * 81 + 4 * 9 + 8, inside = 4 * 81 + 4 * 9 + 4;
  const RateSums<3> s = rate_sums<3, true>(in, face, c.begin[face], c.end[face]);
  const Eigen::Matrix3d velocity_sum = Eigen::Matrix3d::Map(&s.velocity_sum[0][0]).transpose();
  const Eigen::Matrix3d moment = Eigen::Matrix3d::Map(&s.moment[0][0]).transpose();
  EXPECT_NEAR(moment(2, 2), 0.5, 0.1);
  EXPECT_GT(velocity_sum.trace(), 0.1e4);
  EXPECT_LT(std::abs((velocity_sum * moment.inverse()).trace()), 1e-9 * G.norm());
  const RateSums<3> t = rate_sums<3, true>(in, inside, c.begin[inside], c.end[inside]);
  EXPECT_LT(std::abs(Eigen::Matrix3d::Map(&t.velocity_sum[0][0]).trace()), 0.05e4);
}

TEST(PairSums, SymmetricForcesConserveMomentum) {
  Eigen::Matrix3d G;
  G << -3e4, 1e3, 0, 2e3, -1e4, 5e3, 0, -1e3, -2e4;  // compressing: the viscosity acts
  Cloud c = lattice(6, G, 5);
  c.add_artificial_stress(9);
  const PairInputs<3> in = c.inputs();
  // sum_a m_a dv_a/dt = sum_a sum_b m_a m_b (S_a + S_b - Pi_ab I) grad_a W_ab = 0 because
  // grad_a W_ab = -grad_b W_ba and the bracket is symmetric in a, b.
  Eigen::Vector3d momentum_rate = Eigen::Vector3d::Zero();
  double scale = 0;
  for (std::size_t a = 0; a < c.size(); ++a) {
    const ForceSums<3> s = force_sums<3>(in, a, c.begin[a], c.end[a]);
    const ForceSums<3> r = artificial_stress_acceleration<3>(in, a, c.begin[a], c.end[a]);
    const Eigen::Vector3d acc = Eigen::Vector3d::Map(s.acceleration) -
                                c.pressure_over_rho2[a] * Eigen::Vector3d::Map(s.mass_gradient) +
                                Eigen::Vector3d::Map(r.acceleration);
    momentum_rate += c.mass[a] * acc;
    scale += c.mass[a] * acc.norm();
  }
  ASSERT_GT(scale, 0);
  EXPECT_LT(momentum_rate.norm(), 1e-12 * scale);
}

/// The acceleration the simulation assembles from the sums of a fluid cloud (stress -p I):
/// sum m_b (S_b - Pi I) grad W + S_a sum m_b grad W - max(p_a, 0) / rho_a^2 times the other
/// materials' share when they exchange only pressure.
Eigen::Vector3d fluid_acceleration(const Cloud& c, const PairInputs<3>& in, std::size_t a) {
  const ForceSums<3> s = force_sums<3>(in, a, c.begin[a], c.end[a]);
  return Eigen::Vector3d::Map(s.acceleration) -
         c.pressure_over_rho2[a] * Eigen::Vector3d::Map(s.mass_gradient) -
         std::max(c.pressure_over_rho2[a], 0.0) * Eigen::Vector3d::Map(s.other_mass_gradient);
}

/// Two materials: the particles with x > x_interface get material 1 and `ratio` times the
/// density and mass (the products next to the steel are 4.5 times lighter).
void split_materials(Cloud& c, double x_interface, double ratio) {
  for (std::size_t a = 0; a < c.size(); ++a) {
    if (c.x(a)[0] <= x_interface) continue;
    c.material[a] = 1;
    c.mass[a] *= ratio;
    c.density[a] *= ratio;
    c.pressure_over_rho2[a] /= ratio * ratio;
    for (int i = 0; i < 9; i += 4) c.stress_over_rho2[9 * a + i] /= ratio * ratio;
  }
}

TEST(PairSums, InterfaceFormsConserveMomentum) {
  Eigen::Matrix3d G;
  G << -3e4, 1e3, 0, 2e3, -1e4, 5e3, 0, -1e3, -2e4;
  Cloud c = lattice(6, G, 5);
  split_materials(c, 2.5e-3, 1.0 / 4.5);
  std::vector<double> contact(c.size());
  for (std::size_t a = 0; a < c.size(); ++a) contact[a] = std::max(c.pressure_over_rho2[a], 0.0);
  for (const bool volume : {false, true})
    for (const bool pressure_only : {false, true}) {
      PairInputs<3> in = c.inputs();
      in.interface_volume_form = volume;
      in.interface_pressure_contact = pressure_only;
      in.contact_pressure_over_rho2 = contact.data();
      // each pair's force is antisymmetric in a, b in every form: sum_a m_a dv_a/dt = 0
      Eigen::Vector3d momentum_rate = Eigen::Vector3d::Zero();
      double scale = 0;
      for (std::size_t a = 0; a < c.size(); ++a) {
        const Eigen::Vector3d acc = fluid_acceleration(c, in, a);
        momentum_rate += c.mass[a] * acc;
        scale += c.mass[a] * acc.norm();
      }
      ASSERT_GT(scale, 0);
      EXPECT_LT(momentum_rate.norm(), 1e-12 * scale)
          << "volume " << volume << ", pressure " << pressure_only;
    }
}

TEST(PairSums, VolumeFormExertsNoForceOfAUniformPressureAcrossADensityRatio) {
  // A regular lattice (no jitter) at rest under one pressure p, half of it 4.5 times lighter:
  // at an interior particle sum_b V_b grad W = 0 by the lattice's symmetry, so the volume form's
  // force -(2 p / rho_a) sum_b V_b grad W vanishes; Eq. 1's -p sum_b m_b (1/rho_a^2 +
  // 1/rho_b^2) grad W does not at the interface (m_b / rho_b^2 jumps there).
  Cloud c;
  const double dx = 1e-3, rho = 7800, p = 1e9;
  const int n = 8;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        c.add(dx * Eigen::Vector3d(i, j, k), Eigen::Vector3d::Zero(), rho * dx * dx * dx, rho,
              1.2 * dx, p);
  c.find_neighbours();
  c.artificial_stress.assign(9 * c.size(), 0.0);
  split_materials(c, 3.5 * dx, 1.0 / 4.5);
  const std::size_t a = (3 * n + 3) * n + 3;  // x = 3 dx, next to the interface at 3.5 dx
  PairInputs<3> in = c.inputs();
  const double eq1 = fluid_acceleration(c, in, a).norm();
  in.interface_volume_form = true;
  const double volume = fluid_acceleration(c, in, a).norm();
  const double scale = p / (rho * dx);  // the acceleration of a pressure p over one spacing
  EXPECT_GT(eq1, 0.1 * scale);          // measured: Eq. 1's spurious force at the interface
  EXPECT_LT(volume, 1e-10 * scale);
}

TEST(PairSums, ArtificialStressTermsMatchGrayMonaghanSwift) {
  Eigen::Matrix3d G;
  G << 2e4, 1e3, 0, 2e3, -1e4, 5e3, 0, -1e3, 1e4;
  Cloud c = lattice(5, G, 7);
  c.add_artificial_stress(13);
  const PairInputs<3> in = c.inputs();
  const Kernel<3> kernel(KernelType::cubic_spline);
  // Gray et al. 2001, Eq. 4.3 with n = 4: the pair term m_b f^4 (R_a + R_b) grad_a W_ab with
  // f = W(r, h_ab) / W(dx, h_ab), written out pair by pair with the scalar kernel.
  for (std::size_t a : {std::size_t(62), std::size_t(63), std::size_t(0)}) {
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    double expected_heating = 0;
    const Eigen::Matrix3d ra = Eigen::Matrix3d::Map(&c.artificial_stress[9 * a]);
    for (std::size_t k = c.begin[a]; k < c.end[a]; ++k) {
      const std::size_t b = c.neighbour[k];
      const Eigen::Vector3d x_ab = c.x(a) - c.x(b);
      const double h_ab = 0.5 * (c.smoothing[a] + c.smoothing[b]);
      const double f = kernel.value(x_ab.norm(), h_ab) / kernel.value(c.spacing, h_ab);
      // the gradient factor rounded to float, as the lists keep it (the sum's algebra is
      // checked here, not the factor's precision: docs/sph.md, "Memory per pair")
      const double factor = static_cast<float>(kernel.gradient_factor(x_ab.norm(), h_ab));
      const Eigen::Vector3d grad = factor * x_ab;
      const Eigen::Matrix3d rb = Eigen::Matrix3d::Map(&c.artificial_stress[9 * b]);
      const Eigen::Vector3d term = c.mass[b] * std::pow(f, 4) * (ra + rb) * grad;
      expected += term;
      const Eigen::Vector3d dv =
          Eigen::Vector3d::Map(&c.velocity[3 * b]) - Eigen::Vector3d::Map(&c.velocity[3 * a]);
      expected_heating += 0.5 * dv.dot(term);
    }
    const ForceSums<3> s = artificial_stress_acceleration<3>(in, a, c.begin[a], c.end[a]);
    ASSERT_GT(expected.norm(), 0);
    EXPECT_LT((Eigen::Vector3d::Map(s.acceleration) - expected).norm(), 1e-10 * expected.norm());
    EXPECT_NEAR(artificial_stress_heating<3>(in, a, c.begin[a], c.end[a]), expected_heating,
                1e-10 * std::fabs(expected_heating));
  }
}

TEST(PairSums, UniformFluidSumsAgreeWithTheGeneralSums) {
  Eigen::Matrix3d G;
  G << -3e4, 1e3, 0, 2e3, -1e4, 5e3, 0, -1e3, 2e4;
  Cloud c = lattice(6, G, 11);
  // The fast path's precondition: one material; the masses may differ (a charge laid out in
  // cylindrical cells).
  for (std::size_t a = 0; a < c.size(); ++a) {
    c.mass[a] = 7800e-9 * (1.0 + 0.2 * std::sin(0.7 * static_cast<double>(a)));
    c.volume[a] = c.mass[a] / c.density[a];
  }
  const PairInputs<3> in = c.inputs();
  for (std::size_t a = 0; a < c.size(); ++a) {
    const RateSums<3> general = rate_sums<3, false>(in, a, c.begin[a], c.end[a]);
    const RateSums<3> fluid = uniform_fluid_rate_sums<3>(in, a, c.begin[a], c.end[a]);
    const double tolerance = 1e-12 * (std::fabs(general.divergence) + 1.0);
    EXPECT_NEAR(fluid.divergence, general.divergence, tolerance);
    EXPECT_NEAR(fluid.viscous_heating, general.viscous_heating,
                1e-12 * std::fabs(general.viscous_heating) + 1e-300);
    EXPECT_DOUBLE_EQ(fluid.max_mu, general.max_mu);
    // A fluid's stress is -p I: its stress power -p tr(W) / rho^2 needs only the trace, which
    // the fast path returns as an isotropic W.
    double trace_general = 0, trace_fluid = 0;
    for (int i = 0; i < 3; ++i) {
      trace_general += general.weighted[i][i];
      trace_fluid += fluid.weighted[i][i];
      for (int j = 0; j < 3; ++j) {
        if (j != i) {
          EXPECT_EQ(fluid.weighted[i][j], 0.0);
        }
      }
      EXPECT_NEAR(fluid.weighted[i][i], fluid.weighted[0][0], 1e-15 * std::fabs(trace_fluid));
    }
    EXPECT_NEAR(trace_fluid, trace_general, 1e-12 * std::fabs(trace_general) + 1e-9);
    const ForceSums<3> f_general = force_sums<3>(in, a, c.begin[a], c.end[a]);
    const ForceSums<3> f_fluid = uniform_fluid_force_sums<3>(in, a, c.begin[a], c.end[a]);
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(f_fluid.acceleration[d], f_general.acceleration[d],
                  1e-12 * std::fabs(f_general.acceleration[d]) + 1e-6);
      EXPECT_NEAR(f_fluid.mass_gradient[d], f_general.mass_gradient[d],
                  1e-12 * std::fabs(f_general.mass_gradient[d]) + 1e-9);
    }
  }
}

TEST(PairSums, WorkSumsArePowerSumsWithTheViscosityOfOtherVelocities) {
  // The work sums read the work velocity for the power and the viscosity velocity for Pi_ab:
  // with both the same they are the rates' energy sums; with a uniform translation added to
  // the work velocity (no relative motion: no work) they are those of the viscosity velocity
  // alone, and with a translation added to the viscosity velocity, unchanged (Pi_ab reads only
  // differences).
  Eigen::Matrix3d G;
  G << -3e4, 1e3, 0, 2e3, -1e4, 5e3, 0, -1e3, 2e4;
  Cloud c = lattice(6, G, 11);
  PairInputs<3> in = c.inputs();
  std::vector<double> shifted = c.velocity;
  for (std::size_t i = 0; i < shifted.size(); ++i) shifted[i] += 40.0 * static_cast<double>(i % 3);
  for (std::size_t a = 0; a < c.size(); a += 7) {
    in.velocity = c.velocity.data();
    in.viscosity_velocity = c.velocity.data();
    const RateSums<3> rates = rate_sums<3, true>(in, a, c.begin[a], c.end[a]);
    const RateSums<3> same = work_sums<3, true>(in, a, c.begin[a], c.end[a]);
    in.viscosity_velocity = shifted.data();
    const RateSums<3> translated_viscosity = work_sums<3, true>(in, a, c.begin[a], c.end[a]);
    const double scale = std::fabs(rates.viscous_heating) + 1e-300;
    EXPECT_NEAR(same.viscous_heating, rates.viscous_heating, 1e-12 * scale);
    EXPECT_NEAR(translated_viscosity.viscous_heating, rates.viscous_heating, 1e-9 * scale);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(same.weighted[i][j], rates.weighted[i][j],
                    1e-12 * std::fabs(rates.weighted[i][j]) + 1e-12);
      }
    in.velocity = shifted.data();  // the work velocity translated: the same relative motion
    in.viscosity_velocity = c.velocity.data();
    const RateSums<3> translated_work = work_sums<3, true>(in, a, c.begin[a], c.end[a]);
    EXPECT_NEAR(translated_work.viscous_heating, rates.viscous_heating, 1e-9 * scale);
  }
}

/// A regular n^3 lattice of spacing dx, h = 1.2 dx (the rings'), at rest, with the density field
/// rho(x) and masses rho dx^3 (every V_b = dx^3).
template <class Density>
Cloud regular_lattice(int n, Density rho) {
  Cloud c;
  const double dx = 1e-3;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d x = dx * Eigen::Vector3d(i, j, k);
        c.add(x, Eigen::Vector3d::Zero(), rho(x) * dx * dx * dx, rho(x), 1.2 * dx, 0.0);
      }
  c.find_neighbours();
  c.artificial_stress.assign(9 * c.size(), 0.0);
  return c;
}

TEST(PairSums, DensityLaplacianOfAQuadraticFieldAndItsConservation) {
  // rho = rho0 (1 + q (x^2 + 2 y^2 - z^2) / L^2) about the centre: lap(rho) = 4 q rho0 / L^2
  // (2 + 4 - 2) everywhere. Brookshaw's 2 sum V_b (rho_a - rho_b) x_ab . grad W / r^2 at a
  // particle with a full support on the lattice: for f = x^2, f_a - f_b = x_ab (2 x_a - x_ab),
  // the 2 x_a term sums to 0 by the lattice's symmetry and the rest is 2 m2 with the lattice
  // second moment m2 = -sum_b dx^3 x_ab^2 (dW/dr)/r (integral: 1). For the cubic spline at
  // h = 1.2 dx, summed by hand over the 7^3 offsets within 2 h (python, 2026-12-23):
  // m2 = 0.98168857. So the sum is 0.98168857 lap(rho), to round-off.
  const double rho0 = 7800, q = 0.01, length = 5e-3, centre = 5e-3;
  auto rho = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d d = x - Eigen::Vector3d::Constant(centre);
    return rho0 * (1 + q * (d[0] * d[0] + 2 * d[1] * d[1] - d[2] * d[2]) / (length * length));
  };
  const Cloud c = regular_lattice(11, rho);
  const PairInputs<3> in = c.inputs();
  const double exact = 4 * q * rho0 / (length * length);
  for (std::size_t a : {std::size_t(5 * 121 + 5 * 11 + 5), std::size_t(4 * 121 + 6 * 11 + 5)}) {
    const RateSums<3> s = rate_sums<3, true>(in, a, c.begin[a], c.end[a]);
    EXPECT_NEAR(s.density_laplacian, 0.98168857 * exact, 1e-7 * exact) << "particle " << a;
  }
  // The pair terms are antisymmetric (equal h and V): sum_a V_a lap(rho)_a = 0 over the whole
  // cloud, its free surfaces included, so the diffusion moves density without creating any.
  double total = 0, scale = 0;
  for (std::size_t a = 0; a < c.size(); ++a) {
    const double term =
        c.volume[a] * rate_sums<3, true>(in, a, c.begin[a], c.end[a]).density_laplacian;
    total += term;
    scale += std::fabs(term);
  }
  EXPECT_LT(std::fabs(total), 1e-12 * scale);
}

TEST(PairSums, DensityLaplacianIgnoresTheOtherMaterial) {
  // Across an interface the density jumps (steel 7800 against products ~1700): the diffusion
  // acts within one material only, so a uniform steel next to products sees lap(rho) = 0.
  Cloud c =
      regular_lattice(7, [](const Eigen::Vector3d& x) { return x[0] < 3e-3 ? 7800.0 : 1700.0; });
  for (std::size_t a = 0; a < c.size(); ++a) c.material[a] = c.x(a)[0] < 3e-3 ? 0 : 1;
  const PairInputs<3> in = c.inputs();
  const std::size_t a = 2 * 49 + 3 * 7 + 3;  // x = 2 dx: steel with product neighbours
  ASSERT_EQ(c.material[a], 0);
  const RateSums<3> s = rate_sums<3, true>(in, a, c.begin[a], c.end[a]);
  EXPECT_EQ(s.density_laplacian, 0.0);
}

TEST(PairSums, FilledMomentCountsEveryNeighbourAndTheOwnMomentTheMaterialsOwn) {
  // The divergence correction inverts the moment over every neighbour: at an interface the
  // other material fills the support, so it is ~ I as inside (the lattice's second moment of
  // the cubic spline, 0.98 at h = 1.2 dx), while the own material's moment is cut across it.
  Cloud c =
      regular_lattice(7, [](const Eigen::Vector3d& x) { return x[0] < 3e-3 ? 7800.0 : 1700.0; });
  for (std::size_t a = 0; a < c.size(); ++a) c.material[a] = c.x(a)[0] < 3e-3 ? 0 : 1;
  const PairInputs<3> in = c.inputs();
  const std::size_t a = 2 * 49 + 3 * 7 + 3;  // the steel's last layer before the products
  const RateSums<3> s = rate_sums<3, true>(in, a, c.begin[a], c.end[a]);
  const Eigen::Matrix3d own = Eigen::Matrix3d::Map(&s.moment[0][0]).transpose();
  const Eigen::Matrix3d all = Eigen::Matrix3d::Map(&s.filled_moment[0][0]).transpose();
  EXPECT_NEAR(all(0, 0), 0.98, 0.02);
  EXPECT_LT((all - all(0, 0) * Eigen::Matrix3d::Identity()).norm(), 0.03);
  EXPECT_LT(own(0, 0), 0.75);             // cut normal to the interface
  EXPECT_GT(own(1, 1), own(0, 0) + 0.1);  // less cut along it
}

/// A ring of particles in hoop tension sigma e_t (x) e_t, at rest: inner radius 10 dx, `layers`
/// rings of particles across the wall and along the axis, equal-angle particles on each circle
/// at about dx apart, m = rho V with V the circle's volume over its particles; v = v_r e_r.
Cloud hoop_ring(int layers, double hoop_stress, double radial_speed) {
  Cloud c;
  const double dx = 1e-3, rho = 7800;
  for (int i = 0; i < layers; ++i) {
    const double r = (10.5 + i) * dx;
    const int n = static_cast<int>(std::lround(2 * M_PI * r / dx));
    for (int k = 0; k < layers; ++k)
      for (int j = 0; j < n; ++j) {
        const double t = 2 * M_PI * (j + 0.5 * (k % 2)) / n;
        const Eigen::Vector3d e_r(std::cos(t), std::sin(t), 0);
        const double volume = 2 * M_PI * r * dx * dx / n;
        c.add(Eigen::Vector3d(r * e_r[0], r * e_r[1], (k + 0.5) * dx), radial_speed * e_r,
              rho * volume, rho, 1.2 * dx, 0.0);
        const Eigen::Vector3d e_t(-e_r[1], e_r[0], 0);
        Eigen::Matrix3d::Map(&c.stress_over_rho2[9 * (c.size() - 1)]) =
            hoop_stress / (rho * rho) * e_t * e_t.transpose();
      }
  }
  c.find_neighbours();
  c.artificial_stress.assign(9 * c.size(), 0.0);
  return c;
}

TEST(PairSums, TheMomentumCorrectionsLReadsTheSurfaceLayersHoopRate) {
  // A free ring of 4 x 4 particles expanding at v_r: every material line along the hoop
  // stretches at v_r / r (the hoop rate of the motion, exactly). Eq. 1's velocity sum reads it
  // through the kernel moment along the hoop, M_tt (~ 0.8 in a face layer, ~ 0.65 on an edge,
  // docs/sph.md "The hoop force"), so the surface particles' material saw 0.6-0.8 of their
  // strain rate. Read with the momentum correction's L (`surface strain rate = momentum
  // correction`): the face layers' hoop rate in full, the edges' to ~ 0.65 / 0.75 = 0.87 (L's
  // eigenvalues are capped at 4/3).
  const double radial_speed = 300;  // [m/s]
  Cloud c = hoop_ring(4, 1e9, radial_speed);
  const PairInputs<3> in = c.inputs();
  double worst_plain = 1, worst_face = 1, worst_edge = 1, best = 0;
  for (std::size_t a = 0; a < c.size(); ++a) {
    const RateSums<3> s = rate_sums<3, true>(in, a, c.begin[a], c.end[a]);
    const Eigen::Matrix3d velocity_sum = Eigen::Matrix3d::Map(&s.velocity_sum[0][0]).transpose();
    const Eigen::Matrix3d L = momentum_correction<3>(
        MomentBlock<3>(Eigen::Map<const MomentBlock<3>>(&s.filled_moment[0][0])));
    const Eigen::Vector3d x = c.x(a);
    const double r = x.head<2>().norm();
    const Eigen::Vector3d e_t(-x[1] / r, x[0] / r, 0);
    const double hoop_rate = radial_speed / r;
    const double plain = e_t.dot(velocity_sum * e_t) / hoop_rate;
    const double corrected = e_t.dot(velocity_sum * L * e_t) / hoop_rate;
    const int layer = static_cast<int>(std::lround(r / 1e-3 - 10.5)),
              level = static_cast<int>(std::lround(x[2] / 1e-3 - 0.5));
    const bool edge = (layer == 0 || layer == 3) && (level == 0 || level == 3);
    worst_plain = std::min(worst_plain, plain);
    (edge ? worst_edge : worst_face) = std::min(edge ? worst_edge : worst_face, corrected);
    best = std::max(best, corrected);
  }
  // Measured: plain 0.62 at the worst edge; corrected >= 0.975 in the faces, >= 0.83 on the
  // edges (their M_tt ~ 0.62), <= 1.02 anywhere.
  EXPECT_LT(worst_plain, 0.7);
  EXPECT_GT(worst_face, 0.95);
  EXPECT_GT(worst_edge, 0.8);
  EXPECT_LT(best, 1.05);
}

TEST(PairSums, TheMomentumCorrectionCarriesAFreeRingsWholeHoopForce) {
  // A ring in hoop tension s is pulled in by its curvature: the radial force on it is
  // -int s / r dV (integrate div sigma . e_r by parts: grad e_r = e_t (x) e_t / r, and the
  // faces are free). Eq. 1's sums carry this force through the kernel moment along the hoop,
  // M_tt, which the faces cut (~ 0.8 in a face layer, docs/sph.md "The hoop force"): a wall of
  // 4 x 4 particles has 12 of its 16 in a face layer (4 in two), so it carries ~ 0.85 of the
  // force (less: the edges lose more). The
  // corrected form m_b (S_a L_a^T + S_b L_b^T) grad W with L = M^-1 (`momentum_correction`)
  // carries all of it in the face layers and, with L's eigenvalues capped at 4/3, ~ 0.65 x 4/3
  // = 0.87 of it on the 4 edges: ~ (12 + 4 x 0.87) / 16 = 0.97 of the ring's. It still
  // conserves momentum (the pair term is antisymmetric), and its energy equation, S_a : sum
  // m_b (v_b - v_a) (x) L_a^T grad W (the own-material `own_weighted` read with L), returns the
  // forces' power exactly.
  // With `momentum correction floor = 0.6` (the eigenvalues raised to 0.6 only, L <= 5/3) the
  // edges' ~0.62 is corrected in full too: ~1.00 of the force.
  const double hoop_stress = 1e9, radial_speed = 300;  // [Pa], [m/s]
  for (const double floor : {0.75, 0.6}) {
    Cloud c = hoop_ring(4, hoop_stress, radial_speed);
    const std::size_t n = c.size();
    std::vector<double> corrected(9 * n);
    std::vector<Eigen::Matrix3d> correction(n);
    PairInputs<3> in = c.inputs();
    for (std::size_t a = 0; a < n; ++a) {
      const RateSums<3> s = rate_sums<3, true>(in, a, c.begin[a], c.end[a]);
      correction[a] = momentum_correction<3>(
          MomentBlock<3>(Eigen::Map<const MomentBlock<3>>(&s.filled_moment[0][0])), floor);
      Eigen::Matrix3d::Map(&corrected[9 * a]) =
          Eigen::Matrix3d::Map(&c.stress_over_rho2[9 * a]) * correction[a].transpose();
    }
    in.corrected_stress_over_rho2 = corrected.data();
    double exact = 0, plain = 0, with_correction = 0, power = 0, stress_power = 0, scale = 0;
    Eigen::Vector3d momentum_rate = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < n; ++a) {
      const Eigen::Vector3d x = c.x(a), e_r = Eigen::Vector3d(x[0], x[1], 0).normalized();
      const Eigen::Matrix3d stress = Eigen::Matrix3d::Map(&c.stress_over_rho2[9 * a]);
      exact -= c.volume[a] * hoop_stress / x.head<2>().norm();
      const ForceSums<3> s = force_sums<3>(in, a, c.begin[a], c.end[a]);
      plain += c.mass[a] * e_r.dot(Eigen::Vector3d::Map(s.acceleration) +
                                   stress * Eigen::Vector3d::Map(s.mass_gradient));
      const ForceSums<3> t = corrected_force_sums<3>(in, a, c.begin[a], c.end[a]);
      const Eigen::Vector3d acc =
          Eigen::Vector3d::Map(t.acceleration) +
          Eigen::Matrix3d::Map(&corrected[9 * a]) * Eigen::Vector3d::Map(t.mass_gradient);
      with_correction += c.mass[a] * e_r.dot(acc);
      momentum_rate += c.mass[a] * acc;
      scale += c.mass[a] * acc.norm();
      power += c.mass[a] * acc.dot(Eigen::Vector3d::Map(&c.velocity[3 * a]));
      const RateSums<3> r = rate_sums<3, true>(in, a, c.begin[a], c.end[a]);
      const Eigen::Matrix3d own = Eigen::Matrix3d::Map(&r.own_weighted[0][0]).transpose();
      stress_power += c.mass[a] * (stress.cwiseProduct(own * correction[a])).sum();
    }
    EXPECT_LT(plain / exact, 0.9);
    EXPECT_GT(plain / exact, 0.7);
    EXPECT_NEAR(with_correction / exact, floor == 0.75 ? 0.97 : 1.0, 0.02) << "floor " << floor;
    EXPECT_LT(momentum_rate.norm(), 1e-12 * scale);
    EXPECT_NEAR(power + stress_power, 0.0, 1e-12 * std::abs(power));
    EXPECT_GT(std::abs(power), 0.5 * std::abs(exact) * radial_speed);
  }
}

/// The viscous acceleration of particle a: the forces' sum with no stress (every pressure 0).
Eigen::Vector3d viscous_acceleration(const Cloud& c, std::size_t a) {
  Cloud no_stress = c;
  std::fill(no_stress.stress_over_rho2.begin(), no_stress.stress_over_rho2.end(), 0.0);
  std::fill(no_stress.pressure_over_rho2.begin(), no_stress.pressure_over_rho2.end(), 0.0);
  const PairInputs<3> in = no_stress.inputs();
  return Eigen::Vector3d::Map(force_sums<3>(in, a, c.begin[a], c.end[a]).acceleration);
}

TEST(PairSums, ReconstructedViscosityDoesNotResistAnAffineFlow) {
  // The expanding ring wall's isochoric stretch (tr G = 0). Monaghan's Pi_ab acts on every
  // approaching pair (those across the two thinning directions), a viscous stress of order
  // alpha rho c h |G_zz| = 1.5 x 7800 x 5000 x 1.2e-3 x 5e3 = 0.35 GPa that resists the flow
  // like a strength: it heats at q |G| / rho ~ 4e8 W/kg, and at a face, where the support is
  // cut, it pulls with q / (rho dx) ~ 4e7 m/s^2. With each side's gradient reconstructed to the
  // midpoint, v_ab . x_ab - x_ab . G x_ab = 0 for every pair: no viscous force, no heating.
  const Eigen::Matrix3d G = Eigen::Vector3d(1e4, -0.5e4, -0.5e4).asDiagonal();  // [1/s]
  Cloud c = lattice(7, G, 21);
  const std::size_t inside = 3 * 49 + 3 * 7 + 3, face = 3 * 49 + 3 * 7 + 6;
  const double pull = viscous_acceleration(c, face).norm();  // [m/s^2]
  PairInputs<3> plain = c.inputs();
  plain.viscosity_velocity = c.velocity.data();
  const double heating =
      work_sums<3, true>(plain, inside, c.begin[inside], c.end[inside]).viscous_heating;  // [W/kg]
  EXPECT_GT(pull, 4e6);     // the estimate within a factor 10 (the kernel's moments; 1.3e7)
  EXPECT_GT(heating, 4e7);  // likewise (1.3e8)
  c.reconstruct_viscosity(G);
  PairInputs<3> in = c.inputs();
  in.viscosity_velocity = c.velocity.data();
  for (std::size_t a = 0; a < c.size(); a += 5) {
    EXPECT_LT(viscous_acceleration(c, a).norm(), 1e-9 * pull) << "particle " << a;
    EXPECT_LT(std::fabs(work_sums<3, true>(in, a, c.begin[a], c.end[a]).viscous_heating),
              1e-9 * heating)
        << "particle " << a;
  }
}

/// Two particles 0.8 dx apart along x, of velocities v_a, v_b and velocity gradients L_a, L_b.
Cloud pair_of(double v_a, double v_b, const Eigen::Matrix3d& L_a, const Eigen::Matrix3d& L_b) {
  Cloud c;
  c.add(Eigen::Vector3d(0.8e-3, 0, 0), Eigen::Vector3d(v_a, 0, 0), 7.8e-6, 7800, 1.2e-3, 0);
  c.add(Eigen::Vector3d::Zero(), Eigen::Vector3d(v_b, 0, 0), 7.8e-6, 7800, 1.2e-3, 0);
  c.find_neighbours();
  c.reconstruct_viscosity(L_a);
  for (int i = 0; i < 9; ++i) c.velocity_gradient[9 + i] = L_b(i);
  return c;
}

TEST(PairSums, ReconstructedViscosityKeepsMonaghansAtAJumpAndDampsARecedingPair) {
  const double dx = 1e-3, r = 0.8 * dx, h = 1.2e-3, c0 = 5000, rho = 7800, m = 7.8e-6;
  const double alpha = 1.5, beta = 2.0;
  const double F = Kernel<3>(KernelType::cubic_spline).gradient_factor(r, h);  // (dW/dr)/r
  // Hand value: dv_a/dt = -m_b Pi_ab F x_ab, Pi_ab = (-alpha c mu + beta mu^2) / rho, mu = h
  // v_ab . x_ab / (r^2 + 0.01 h^2) (Monaghan 1992), x_ab = r e_x.
  const auto acceleration = [&](double v_dot_x, bool approach_only) {
    const double mu_l =
        h * (approach_only ? std::min(v_dot_x, 0.0) : v_dot_x) / (r * r + 0.01 * h * h);
    const double mu_q = h * std::min(v_dot_x, 0.0) / (r * r + 0.01 * h * h);
    return -m * (-alpha * c0 * mu_l + beta * mu_q * mu_q) / rho * F * r;
  };
  // A shock: a compressed side (L_a) meets one at rest (L_b = 0): the limiter's slopes differ
  // in sign or vanish, so the pair keeps Monaghan's full Pi_ab of the raw approach.
  const Eigen::Matrix3d compressed = Eigen::Vector3d(-2e5, 0, 0).asDiagonal();
  const Cloud shock = pair_of(-100, 0, compressed, Eigen::Matrix3d::Zero());
  EXPECT_NEAR(viscous_acceleration(shock, 0).x(), acceleration(-100 * r, true),
              1e-6 * std::fabs(acceleration(-100 * r, true)));
  // Particle-scale noise, no gradient on either side: a receding pair, which Monaghan's
  // viscosity leaves alone, is damped by the two-sided linear term (an attraction here).
  const Cloud noise = pair_of(+30, 0, Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero());
  const double expected = acceleration(30 * r, false);
  EXPECT_LT(expected, 0);
  EXPECT_NEAR(viscous_acceleration(noise, 0).x(), expected, 1e-6 * std::fabs(expected));
  // Both sides with the gradient that explains their relative motion: no viscosity at all.
  const Eigen::Matrix3d explains = Eigen::Vector3d(-100 / r, 0, 0).asDiagonal();
  const Cloud affine = pair_of(-100, 0, explains, explains);
  EXPECT_LT(viscous_acceleration(affine, 0).norm(), 1e-9 * std::fabs(acceleration(-100 * r, true)));
}

TEST(PairSums, ReconstructedViscosityConservesMomentumAndBooksItsWorkAsHeat) {
  // Random velocities and random gradients per particle: Pi_ab is symmetric in a and b (both
  // sides' reconstructions enter the same way), so sum_a m_a dv_a/dt = 0, and the work sums'
  // heating is minus the viscous forces' power: sum_a m_a (dv_a/dt . v_a + heating_a) = 0.
  Eigen::Matrix3d G;
  G << -3e4, 1e3, 0, 2e3, -1e4, 5e3, 0, -1e3, 2e4;
  Cloud c = lattice(6, G, 17);
  c.reconstruct_viscosity(G);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& v : c.velocity) v += 20.0 * u(rng);
  for (double& l : c.velocity_gradient) l += 1e4 * u(rng);
  PairInputs<3> in = c.inputs();
  in.viscosity_velocity = c.velocity.data();
  Eigen::Vector3d momentum_rate = Eigen::Vector3d::Zero();
  double power = 0, heating = 0, scale = 0;
  for (std::size_t a = 0; a < c.size(); ++a) {
    const Eigen::Vector3d acc = viscous_acceleration(c, a);
    momentum_rate += c.mass[a] * acc;
    scale += c.mass[a] * acc.norm();
    power += c.mass[a] * acc.dot(Eigen::Vector3d::Map(&c.velocity[3 * a]));
    heating += c.mass[a] * work_sums<3, true>(in, a, c.begin[a], c.end[a]).viscous_heating;
  }
  ASSERT_GT(scale, 0);
  EXPECT_LT(momentum_rate.norm(), 1e-12 * scale);
  EXPECT_GT(heating, 0);  // dissipative
  EXPECT_NEAR(power + heating, 0.0, 1e-10 * heating);
}

}  // namespace
}  // namespace ringfrag::sph
