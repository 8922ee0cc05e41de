// The total-Lagrangian bonds (sph/total_lagrangian.hpp) against exact properties: on a jittered
// block of particles (no lattice symmetry), an affine motion x = A X + c, v = B X gives F = A and
// L = B A^-1 at every particle, the surfaces and corners included (the corrected gradient is
// exact for linear fields), whatever the stretch; the hourglass control is then zero; the bond
// forces conserve momentum and their power is minus the stress power sum_a V0_a P_a : dF_a for
// any stresses and velocities (the discrete identity that conserves energy); a failed particle's
// bonds are gone; a particle compressed fivefold or inverted is torn out; a failed particle cuts
// the bonds it lies on (sph/crack_surface.hpp), so that a failed layer, bridged by the bonds of
// 2.4 dx otherwise, separates the block.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <random>
#include <vector>

#include "sph/crack_surface.hpp"
#include "sph/fragments.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/total_lagrangian.hpp"

namespace ringfrag::sph {
namespace {

constexpr int kDim = 3;
using Vec3 = Vec<kDim>;

/// A 6 x 6 x 6 block of dx = 1 mm, each particle jittered by up to 0.15 dx, moved by x = A X + c.
struct Block {
  Particles<kDim> p;
  NeighbourSearch<kDim> search;
  BondNetwork<kDim> bonds;
  std::vector<float> gradient_factor;
  const Kernel<kDim> kernel{KernelType::cubic_spline};
  static constexpr double dx = 1e-3, rho = 7800;

  explicit Block(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, unsigned seed = 7) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-0.15 * dx, 0.15 * dx);
    const Vec3 shift(0.3e-3, -0.2e-3, 0.1e-3);
    std::uint64_t id = 0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (int k = 0; k < 6; ++k) {
          const Vec3 reference =
              dx * Vec3(i, j, k) + Vec3(jitter(random), jitter(random), jitter(random));
          p.add(reference, Vec3(b * reference), rho * dx * dx * dx, rho, 0.0, 1.2 * dx, 0,
                Role::ring, id++, MaterialState{});
          p.position.back() = a * reference + shift;
          p.bonded.back() = 1;
          p.sound_speed.back() = 5000;
        }
    // Reach every bond at the current places (the longest stretch of A).
    const double stretch = Eigen::JacobiSVD<Eigen::Matrix3d>(a).singularValues()[0];
    for (std::size_t n = 0; n < p.size(); ++n) p.bond_reach[n] = 1.05 * stretch * 1.2 * dx;
    search.build(p, 0.0);
    gradient_factor.assign(search.slot_count(), 0.0);
    bonds.build(p, search, gradient_factor.data(), p.size(), kernel);
  }

  PairInputs<kDim> inputs() const {
    PairInputs<kDim> in{};
    in.position = p.position.data()->data();
    in.velocity = p.velocity.data()->data();
    in.mass = p.mass.data();
    in.density = p.density.data();
    in.smoothing_length = p.smoothing_length.data();
    in.sound_speed = p.sound_speed.data();
    in.gradient_factor = gradient_factor.data();
    in.neighbour = search.neighbour_data();
    return in;
  }
};

Eigen::Matrix3d stretch_and_shear() {
  Eigen::Matrix3d a;  // a hoop-like stretch of 2.2 with thinning and shear
  a << 2.2, 0.3, 0.0, 0.1, 0.5, 0.2, 0.0, -0.1, 0.9;
  return a;
}

Eigen::Matrix3d velocity_gradient_field() {
  Eigen::Matrix3d b;
  b << 1e4, -2e3, 5e2, 3e3, -8e3, 1e3, 0.0, 4e2, -2e3;
  return b;
}

TEST(Bonds, AffineMotionGivesExactDeformationAndVelocityGradient) {
  const Eigen::Matrix3d a = stretch_and_shear(), b = velocity_gradient_field();
  const Block block(a, b);
  const PairInputs<kDim> in = block.inputs();
  const Eigen::Matrix3d expected_l = b * a.inverse();  // v = B X = B A^-1 (x - c)
  for (std::size_t n = 0; n < block.p.size(); ++n) {
    ASSERT_FALSE(block.bonds.detached(n)) << "particle " << n;
    const BondRates r = bond_rates(in, block.p, block.bonds, n);
    ASSERT_FALSE(r.torn);
    EXPECT_LT((r.deformation_gradient - a).norm(), 1e-10 * a.norm()) << "particle " << n;
    EXPECT_LT((r.velocity_gradient - expected_l).norm(), 1e-9 * expected_l.norm())
        << "particle " << n;
  }
}

TEST(Bonds, AParticleCompressedFivefoldIsTornOut) {
  // The wall thins to about half; below a stretch of 0.2 the bonds are an artefact
  // (total_lagrangian.cpp, kTornStretch). Inverted (det F < 0) is torn too.
  for (const double stretch : {0.15, -0.5}) {
    const Eigen::Matrix3d a = Eigen::Vector3d(1.3, stretch, 1.0).asDiagonal();
    const Block block(a, Eigen::Matrix3d::Zero());
    const PairInputs<kDim> in = block.inputs();
    for (std::size_t n = 0; n < block.p.size(); ++n)
      EXPECT_TRUE(bond_rates(in, block.p, block.bonds, n).torn) << "stretch " << stretch;
  }
  const Block intact(Eigen::Vector3d(1.3, 0.3, 1.0).asDiagonal(), Eigen::Matrix3d::Zero());
  EXPECT_FALSE(bond_rates(intact.inputs(), intact.p, intact.bonds, 100).torn);
}

TEST(Bonds, HourglassControlIsZeroForAnAffineMotion) {
  const Eigen::Matrix3d a = stretch_and_shear();
  Block block(a, Eigen::Matrix3d::Zero());
  for (std::size_t n = 0; n < block.p.size(); ++n) block.p.deformation_gradient[n] = a;
  const PairInputs<kDim> in = block.inputs();
  for (std::size_t n = 0; n < block.p.size(); ++n) {
    const BondAccelerations<kDim> f = bond_accelerations(in, block.p, block.bonds, n, 10.0);
    // scale: alpha rho c^2 dx^2 / m ~ 1e13 m/s^2 per metre of error; exact motion: round-off
    EXPECT_LT(f.hourglass.norm(), 1e-3) << "particle " << n;
  }
}

TEST(Bonds, ForcesConserveMomentumAndTheirPowerIsMinusTheStressPower) {
  const Eigen::Matrix3d a = stretch_and_shear();
  Block block(a, velocity_gradient_field());
  std::mt19937 random(3);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (std::size_t n = 0; n < block.p.size(); ++n) {  // arbitrary velocities and stresses
    block.p.velocity[n] = 100.0 * Vec3(gauss(random), gauss(random), gauss(random));
    Eigen::Matrix3d sigma;
    for (int i = 0; i < 9; ++i) sigma(i / 3, i % 3) = 1e9 * gauss(random);
    block.p.deformation_gradient[n] = a;
    block.p.bond_stress[n] =
        bond_stress_of(sigma, block.p.deformation_gradient[n], block.bonds.correction_inverse(n));
  }
  const PairInputs<kDim> in = block.inputs();
  Vec3 momentum = Vec3::Zero(), scale = Vec3::Zero();
  double power = 0, stress_power = 0, power_scale = 0;
  for (std::size_t n = 0; n < block.p.size(); ++n) {
    const BondAccelerations<kDim> f = bond_accelerations(in, block.p, block.bonds, n, 0.0);
    const Vec3 force = block.p.mass[n] * f.stress;
    momentum += force;
    scale += force.cwiseAbs();
    power += force.dot(block.p.velocity[n]);
    power_scale += std::abs(force.dot(block.p.velocity[n]));
    // sum_b V0_b (v_b - v_a) (x) g_ab: dF K (so that P K^-T : it = P : dF)
    Eigen::Matrix3d rate = Eigen::Matrix3d::Zero();
    for (std::size_t k = block.bonds.bonds_begin(n); k < block.bonds.bonds_end(n); ++k) {
      const Bond<kDim>& bond = block.bonds.bond(k);
      rate += block.p.reference_volume[bond.other] *
              (block.p.velocity[bond.other] - block.p.velocity[n]) * bond.gradient.transpose();
    }
    stress_power += block.p.reference_volume[n] * (block.p.bond_stress[n].cwiseProduct(rate)).sum();
  }
  for (int d = 0; d < kDim; ++d) EXPECT_LT(std::abs(momentum[d]), 1e-12 * scale[d]);
  EXPECT_LT(std::abs(power + stress_power), 1e-12 * power_scale);
}

TEST(Bonds, AFailedParticleLosesItsBonds) {
  Block block(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Zero());
  const std::size_t centre = 2 * 36 + 2 * 6 + 2;  // an interior particle
  std::size_t partners = 0;
  for (std::size_t n = 0; n < block.p.size(); ++n) {
    for (std::size_t k = block.bonds.bonds_begin(n); k < block.bonds.bonds_end(n); ++k)
      partners += block.bonds.bond(k).other == centre;
  }
  EXPECT_EQ(partners, block.bonds.bonds_end(centre) - block.bonds.bonds_begin(centre));
  EXPECT_GT(partners, 20u);  // the 3D support of 2.4 dx holds ~ 56 particles
  block.p.bonded[centre] = 0;
  block.bonds.build(block.p, block.search, block.gradient_factor.data(), block.p.size(),
                    block.kernel);
  EXPECT_EQ(block.bonds.bonds_end(centre), block.bonds.bonds_begin(centre));
  for (std::size_t n = 0; n < block.p.size(); ++n) {
    for (std::size_t k = block.bonds.bonds_begin(n); k < block.bonds.bonds_end(n); ++k)
      EXPECT_NE(block.bonds.bond(k).other, centre);
  }
}

TEST(CrackSurface, CutsABondWithinItsRadiusAndBetweenItsEnds) {
  // One failed particle at the origin, V0 = (1 mm)^3, factor 0.5: rho_c = 0.5 mm (hand values).
  Particles<kDim> p;
  p.add(Vec3::Zero(), Vec3::Zero(), 7.8e-6, 7800, 0.0, 1.2e-3, 0, Role::ring, 0, MaterialState{});
  p.history[0].failed = true;
  CrackSurface<kDim> cracks;
  cracks.rebuild(p, {0.5});
  const double mm = 1e-3;
  EXPECT_TRUE(cracks.cuts(Vec3(-mm, 0.4 * mm, 0), Vec3(mm, 0.4 * mm, 0)));      // 0.4 mm off
  EXPECT_FALSE(cracks.cuts(Vec3(-mm, 0.6 * mm, 0), Vec3(mm, 0.6 * mm, 0)));     // 0.6 mm off
  EXPECT_FALSE(cracks.cuts(Vec3(0.1 * mm, 0, 0), Vec3(2 * mm, 0, 0)));          // c not between
  EXPECT_TRUE(cracks.cuts(Vec3(-mm, -mm, 0.3 * mm), Vec3(mm, mm, -0.3 * mm)));  // through it
  EXPECT_TRUE(cracks.near(Vec3(1.4 * mm, 0, 0), mm));                           // 1.4 < 1 + 0.5 mm
  EXPECT_FALSE(cracks.near(Vec3(1.6 * mm, 0, 0), mm));
  cracks.rebuild(p, {0.0});  // factor 0: the material cuts nothing
  EXPECT_TRUE(cracks.empty());
}

/// Fails the layer k = 2 of the block (z ~ 2 dx) and counts the bonds across it (one end below
/// z = 1.5 dx, the other above 2.5 dx) and the fragments, with the cut radius `factor`.
struct FailedLayer {
  std::size_t across = 0, fragments = 0;
};
FailedLayer fail_layer(double factor) {
  Block block(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Zero());
  for (std::size_t n = 0; n < block.p.size(); ++n) {
    if (n % 6 == 2) {  // particle (i, j, k) is n = 36 i + 6 j + k
      block.p.history[n].failed = true;
      block.p.bonded[n] = 0;
    }
  }
  CrackSurface<kDim> cracks;
  cracks.rebuild(block.p, {factor});
  block.bonds.build(block.p, block.search, block.gradient_factor.data(), block.p.size(),
                    block.kernel, &cracks);
  FailedLayer out;
  const double dx = Block::dx;
  for (std::size_t n = 0; n < block.p.size(); ++n) {
    for (std::size_t k = block.bonds.bonds_begin(n); k < block.bonds.bonds_end(n); ++k) {
      const double za = block.p.initial_position[n][2];
      const double zb = block.p.initial_position[block.bonds.bond(k).other][2];
      out.across += std::min(za, zb) < 1.5 * dx && std::max(za, zb) > 2.5 * dx;
    }
  }
  out.fragments = find_fragments(block.p, block.search, 2, &cracks).fragments.size();
  return out;
}

TEST(Bonds, AFailedLayerCutsEveryBondAcrossItAndSeparatesTheBlock) {
  // Without cuts the bonds of 2.4 dx bridge one failed layer: the block stays one piece.
  const FailedLayer bridged = fail_layer(0.0);
  EXPECT_GT(bridged.across, 100u);
  EXPECT_EQ(bridged.fragments, 1u);
  // rho_c = 0.75 dx > dx / sqrt 2: no bond crosses a complete failed layer (the jitter of
  // 0.15 dx roughens it), and the two sides are two fragments.
  const FailedLayer cut = fail_layer(0.75);
  EXPECT_EQ(cut.across, 0u);
  EXPECT_EQ(cut.fragments, 2u);
}

}  // namespace
}  // namespace ringfrag::sph
