// Scene builders: the ring layouts (masses against the exact annulus, symmetry, seeds, jitter,
// the pressure scene's bore surface) and the Noh and rubber-ring scenes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <set>

#include "sph/scene.hpp"

namespace ringfrag::sph {
namespace {

Scene<3> scene3(const std::string& name, double dx, const std::string& extra = "") {
  const Parameters p = Parameters::from_string("set scene = " + name +
                                               "\nset dx = " + exact_number(dx) + "\n" + extra);
  return build_scene<3>(p);
}

double mass_of(const Particles<3>& p, Role role) {
  double mass = 0;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (p.role[a] == role) mass += p.mass[a];
  }
  return mass;
}

// The 1:1 ring of REFERENCE.md section 1: ri = 19.05 mm, ro = 28.6 mm, h = 9.5 mm, steel
// rho0 = 7800 kg/m^3, the charge (rho0 = 1740) 45 mm below and 32 mm above the ring.
constexpr double kRi = 19.05e-3, kRo = 28.6e-3, kH = 9.5e-3;
const double kRingMass = M_PI * (kRo * kRo - kRi * kRi) * kH * 7800.0;  // 0.10593 kg
const double kChargeMass = M_PI * kRi * kRi * (kH + 45e-3 + 32e-3) * 1740.0;

TEST(RingLayouts, RingAndChargeMassesAreExactAtEveryDx) {
  // Each particle's mass is rho0 times its cell's volume; the cells fill the annulus (and the
  // charge's cylinder) exactly, so the masses hold within 0.5 % (the requirement) at
  // any dx: the cubic lattice's points alone were 3.4 % light at 1.5 mm and 1.7 % heavy at
  // 0.879 mm. The reference is pi (ro^2 - ri^2) h rho0 from the dimensions above.
  for (const char* layout : {"cylindrical", "cubic"}) {
    for (double dx : {1.5e-3, 1.2e-3, 1.0e-3, 0.879e-3}) {
      SCOPED_TRACE(std::string(layout) + " at dx = " + exact_number(dx));
      const std::string entry = std::string("set layout = ") + layout + "\n";
      const Scene<3> ring = scene3("ring", dx, entry);
      EXPECT_NEAR(mass_of(ring.particles, Role::ring) / kRingMass, 1.0, 0.005);
      EXPECT_NEAR(mass_of(ring.particles, Role::explosive) / kChargeMass, 1.0, 0.005);
      const Scene<3> alone = scene3("ring pressure", dx, entry);
      EXPECT_NEAR(mass_of(alone.particles, Role::ring) / kRingMass, 1.0, 0.005);
    }
  }
}

TEST(RingLayouts, CubicIsTheStudysLattice) {
  // The lattice counts of docs/sph.md ("Ring scenes and resolution") at the default dx.
  const Scene<3> s = scene3("ring", 1.5e-3, "set layout = cubic\n");
  std::size_t ring = 0, charge = 0;
  for (std::size_t a = 0; a < s.particles.n_real; ++a) {
    (s.particles.role[a] == Role::ring ? ring : charge) += 1;
    for (int d = 0; d < 3; ++d) {  // at (i + 1/2) dx
      const double i = s.particles.position[a][d] / 1.5e-3 - 0.5;
      EXPECT_NEAR(i, std::round(i), 1e-9);
    }
  }
  EXPECT_EQ(ring, 3888u);
  EXPECT_EQ(charge, 29000u);
}

TEST(RingLayouts, SmoothingLengthFollowsEachParticlesVolume) {
  // h = factor V^(1/3): the ring scenes' steel 1.5 (with_ring_numerics), the case's 1.2 for the
  // charge.
  for (const char* layout : {"cylindrical", "cubic"}) {
    const Scene<3> s = scene3("ring", 1.5e-3, std::string("set layout = ") + layout + "\n");
    const Particles<3>& p = s.particles;
    for (std::size_t a = 0; a < p.n_real; ++a) {
      const double volume = p.mass[a] / p.density[a];
      const double factor = p.role[a] == Role::ring ? 1.5 : 1.2;
      EXPECT_NEAR(p.smoothing_length[a], factor * std::cbrt(volume), 1e-15);
      EXPECT_NEAR(std::cbrt(volume) / 1.5e-3, 1.0, 0.12);  // cells of about dx^3
    }
  }
}

TEST(RingLayouts, AMaterialsOwnSmoothingLengthFactorSetsItsParticlesH) {
  // `steel/sph/smoothing length factor = 1.3`: h = 1.3 V^(1/3) for the ring, the case's 1.2 for
  // the charge; a factor below 0.5 (other than 0, the case's) is refused.
  const Scene<3> s = scene3("ring", 1.5e-3,
                            "subsection steel\nsubsection sph\nset smoothing length factor = "
                            "1.3\nend\nend\n");
  const Particles<3>& p = s.particles;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    const double factor = p.role[a] == Role::ring ? 1.3 : 1.2;
    EXPECT_NEAR(p.smoothing_length[a], factor * std::cbrt(p.mass[a] / p.density[a]), 1e-15);
  }
  EXPECT_THROW(scene3("ring", 1.5e-3,
                      "subsection steel\nsubsection sph\nset smoothing length factor = "
                      "0.3\nend\nend\n"),
               InputError);
}

TEST(RingScene, SurfaceLayersReadTheirStrainRateWithTheMomentumCorrection) {
  // The rings' default with both surface corrections (docs/sph.md, "The surface strain rate");
  // without the momentum correction there is no L to read it with: Eq. 1's rate, and asking
  // for the corrected one is refused.
  EXPECT_EQ(scene3("ring pressure", 3e-3).settings.surface_strain_rate,
            SurfaceStrainRate::momentum_correction);
  EXPECT_EQ(scene3("ring", 3e-3).settings.surface_strain_rate,
            SurfaceStrainRate::momentum_correction);
  EXPECT_EQ(scene3("ring pressure", 3e-3, "set momentum correction = false\n")
                .settings.surface_strain_rate,
            SurfaceStrainRate::uncorrected);
  EXPECT_THROW(scene3("ring pressure", 3e-3,
                      "set momentum correction = false\nset surface strain rate = momentum "
                      "correction\n"),
               InputError);
  EXPECT_EQ(scene3("taylor bar", 3e-3).settings.surface_strain_rate,
            SurfaceStrainRate::uncorrected);
  // The steel rings raise the moment's eigenvalues to 0.6, other scenes to 0.75.
  EXPECT_EQ(scene3("ring pressure", 3e-3).settings.momentum_correction_floor, 0.6);
  EXPECT_EQ(scene3("taylor bar", 3e-3).settings.momentum_correction_floor, 0.75);
}

/// Fraction of the steel particles whose image under `map` (a symmetry of the cubic lattice
/// about the axis) lies within 1 % of dx of a steel particle.
double symmetric_fraction(const Particles<3>& p, double dx,
                          const std::function<Vec<3>(const Vec<3>&)>& map) {
  std::set<std::array<long, 3>> cells;
  auto cell = [dx](const Vec<3>& x) {
    return std::array<long, 3>{std::lround(x[0] / (0.01 * dx)), std::lround(x[1] / (0.01 * dx)),
                               std::lround(x[2] / (0.01 * dx))};
  };
  std::size_t steel = 0, matched = 0;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (p.role[a] == Role::ring) cells.insert(cell(p.position[a])), ++steel;
  }
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (p.role[a] != Role::ring) continue;
    const std::array<long, 3> c = cell(map(p.position[a]));
    bool found = false;
    for (long i = -1; i <= 1 && !found; ++i) {
      for (long j = -1; j <= 1 && !found; ++j) {
        found = cells.count({c[0] + i, c[1] + j, c[2]}) > 0;
      }
    }
    matched += found;
  }
  return static_cast<double>(matched) / static_cast<double>(steel);
}

TEST(RingLayouts, ACoarserChargeHasItsExactMassAndItsOwnSpacing) {
  // `explosive/sph/particle spacing factor = 2`: the charge laid out at 2 dx, the steel at dx.
  // Each layout keeps both masses exact; a charge particle stands for about (2 dx)^3, an eighth
  // as many of them, with h = 1.2 (its own volume)^(1/3).
  for (const char* layout : {"cylindrical", "cubic"}) {
    SCOPED_TRACE(layout);
    const std::string entry = std::string("set layout = ") + layout + "\n";
    const Scene<3> fine = scene3("ring", 1.5e-3, entry);
    const Scene<3> coarse = scene3(
        "ring", 1.5e-3,
        entry +
            "subsection explosive\nsubsection sph\nset particle spacing factor = 2\nend\nend\n");
    EXPECT_NEAR(mass_of(coarse.particles, Role::ring) / kRingMass, 1.0, 0.005);
    EXPECT_NEAR(mass_of(coarse.particles, Role::explosive) / kChargeMass, 1.0, 0.005);
    std::size_t fine_charge = 0, coarse_charge = 0, ring = 0;
    for (std::size_t a = 0; a < fine.particles.n_real; ++a) {
      fine_charge += fine.particles.role[a] == Role::explosive;
    }
    const Particles<3>& p = coarse.particles;
    for (std::size_t a = 0; a < p.n_real; ++a) {
      const double spacing = std::cbrt(p.mass[a] / p.density[a]);
      EXPECT_NEAR(p.smoothing_length[a], (p.role[a] == Role::ring ? 1.5 : 1.2) * spacing, 1e-15);
      const double dx = p.role[a] == Role::explosive ? 3e-3 : 1.5e-3;
      EXPECT_NEAR(spacing / dx, 1.0, 0.25);  // the core's few cells near the axis are smaller
      (p.role[a] == Role::explosive ? coarse_charge : ring) += 1;
    }
    EXPECT_NEAR(static_cast<double>(coarse_charge) / fine_charge, 1.0 / 8.0, 0.03);
  }
  EXPECT_THROW(scene3("ring", 1.5e-3,
                      "subsection explosive\nsubsection sph\nset particle spacing factor = "
                      "0.5\nend\nend\n"),
               InputError);
}

TEST(RingScene, DropsOnlyProductsThatOutrunTheirOwnSoundAwayFromTheRing) {
  // The ring's faces are z = 0 and z = h = 9.5 mm; the margin is one support of the products'
  // largest h, 2 x 2 (growth) x 1.2 x 1.5 mm = 7.2 mm at dx = 1.5 mm. Removed: beyond the
  // margin and moving away faster than the sound speed (no signal reaches back).
  const Scene<3> s = scene3("ring", 1.5e-3);
  const auto& drop = s.boundaries.out_of_reach;
  ASSERT_TRUE(static_cast<bool>(drop));
  const double c = 1000;
  EXPECT_TRUE(drop(Vec<3>(0, 0, -7.3e-3), Vec<3>(0, 0, -1001), c));
  EXPECT_FALSE(drop(Vec<3>(0, 0, -7.3e-3), Vec<3>(0, 0, -999), c));   // a signal gets back
  EXPECT_FALSE(drop(Vec<3>(0, 0, -7.1e-3), Vec<3>(0, 0, -2000), c));  // within the margin
  EXPECT_FALSE(drop(Vec<3>(0, 0, -40e-3), Vec<3>(0, 0, 500), c));     // coming back
  EXPECT_TRUE(drop(Vec<3>(0.02, 0, 9.5e-3 + 7.3e-3), Vec<3>(300, 0, 1001), c));
  EXPECT_FALSE(drop(Vec<3>(0.02, 0, 9.5e-3 + 7.3e-3), Vec<3>(300, 0, 999), c));
  EXPECT_FALSE(drop(Vec<3>(0.05, 0, 5e-3), Vec<3>(5000, 0, 0), c));  // beside the ring: kept
  const Scene<3> kept =
      scene3("ring", 1.5e-3, "subsection ring\nset drop unreachable products = false\nend\n");
  EXPECT_FALSE(static_cast<bool>(kept.boundaries.out_of_reach));
}

TEST(RingLayouts, CylindricalLayersKeepNoLatticeSymmetry) {
  const std::vector<std::function<Vec<3>(const Vec<3>&)>> maps = {
      [](const Vec<3>& x) { return Vec<3>(-x[1], x[0], x[2]); },  // rotation by 90 degrees
      [](const Vec<3>& x) { return Vec<3>(x[0], -x[1], x[2]); },  // mirror about the x axis
      [](const Vec<3>& x) { return Vec<3>(-x[0], x[1], x[2]); },  // mirror about the y axis
      [](const Vec<3>& x) { return Vec<3>(x[1], x[0], x[2]); }};  // mirror about y = x
  const Scene<3> cubic = scene3("ring pressure", 1.5e-3, "set layout = cubic\n");
  const Scene<3> layers = scene3("ring pressure", 1.5e-3);
  for (const auto& map : maps) {
    EXPECT_DOUBLE_EQ(symmetric_fraction(cubic.particles, 1.5e-3, map), 1.0);
    // A layer maps onto itself only when its phase happens to be within ~1 % of a symmetric
    // one: a few per cent of the layers by chance.
    EXPECT_LT(symmetric_fraction(layers.particles, 1.5e-3, map), 0.1);
  }
}

TEST(RingLayouts, CylindricalLayersConformToTheRing) {
  const Scene<3> s = scene3("ring pressure", 1.5e-3);
  const Particles<3>& p = s.particles;
  // round(9.55 / 1.5) = 6 radial layers of 1.5917 mm, round(9.5 / 1.5) = 6 axial of 1.5833 mm.
  std::set<long> radii, heights;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    const double r = std::hypot(p.position[a][0], p.position[a][1]);
    EXPECT_GT(r, kRi);
    EXPECT_LT(r, kRo);
    radii.insert(std::lround(r * 1e7));
    heights.insert(std::lround(p.position[a][2] * 1e7));
  }
  EXPECT_EQ(radii.size(), 6u);
  EXPECT_EQ(heights.size(), 6u);
  EXPECT_NEAR(*radii.begin() * 1e-7, kRi + 0.5 * (kRo - kRi) / 6.0, 1e-7);
  EXPECT_NEAR(*heights.begin() * 1e-7, 0.5 * kH / 6.0, 1e-7);
}

TEST(RingLayouts, SeedsGiveOtherLayoutsReproducibly) {
  const Scene<3> one = scene3("ring", 3e-3);
  const Scene<3> again = scene3("ring", 3e-3, "set layout seed = 1\n");
  const Scene<3> two = scene3("ring", 3e-3, "set layout seed = 2\n");
  ASSERT_EQ(one.particles.n_real, two.particles.n_real);  // the same layers, other phases
  bool differs = false;
  for (std::size_t a = 0; a < one.particles.n_real; ++a) {
    EXPECT_EQ(one.particles.position[a], again.particles.position[a]);
    EXPECT_EQ(one.particles.mass[a], two.particles.mass[a]);
    differs |= one.particles.position[a] != two.particles.position[a];
  }
  EXPECT_TRUE(differs);
}

TEST(RingLayouts, JitterIsBoundedAndReproducibleOnEitherLayout) {
  for (const char* layout : {"cylindrical", "cubic"}) {
    const std::string entry = std::string("set layout = ") + layout + "\n";
    const Scene<3> plain = scene3("ring", 3e-3, entry);
    const Scene<3> jittered = scene3("ring", 3e-3, entry + "set layout jitter = 0.2\n");
    const Scene<3> again = scene3("ring", 3e-3, entry + "set layout jitter = 0.2\n");
    const Scene<3> other_seed =
        scene3("ring", 3e-3, entry + "set layout jitter = 0.2\nset layout seed = 2\n");
    ASSERT_EQ(plain.particles.n_real, jittered.particles.n_real);
    double largest = 0;
    bool differs_from_other_seed = false;
    for (std::size_t a = 0; a < plain.particles.n_real; ++a) {
      const Vec<3> shift = jittered.particles.position[a] - plain.particles.position[a];
      largest = std::max(largest, shift.cwiseAbs().maxCoeff());
      EXPECT_EQ(jittered.particles.position[a], again.particles.position[a]);
      differs_from_other_seed |= jittered.particles.position[a] != other_seed.particles.position[a];
    }
    // Each coordinate moves by at most jitter dx / 2 = 0.3 mm, and some by most of it.
    EXPECT_LE(largest, 0.1 * 3e-3);
    EXPECT_GT(largest, 0.09 * 3e-3);
    EXPECT_TRUE(differs_from_other_seed);
  }
}

TEST(RingLayouts, BoreSurfaceIsTheInnermostLayerAndCarriesTheBoreArea) {
  for (const char* layout : {"cylindrical", "cubic"}) {
    for (double dx : {1.5e-3, 0.879e-3}) {
      SCOPED_TRACE(std::string(layout) + " at dx = " + exact_number(dx));
      const Scene<3> s = scene3("ring pressure", dx, std::string("set layout = ") + layout + "\n");
      const Particles<3>& p = s.particles;
      double area = 0, r_min = INFINITY;
      for (std::size_t a = 0; a < p.n_real; ++a) {
        r_min = std::min(r_min, std::hypot(p.position[a][0], p.position[a][1]));
      }
      for (std::size_t a = 0; a < p.n_real; ++a) {
        if (p.surface_area[a] == 0) continue;
        area += p.surface_area[a];
        const double r = std::hypot(p.position[a][0], p.position[a][1]);
        if (std::string(layout) == "cylindrical") {
          EXPECT_NEAR(r, r_min, 1e-12);  // the innermost layer, at ri + dr / 2
        } else {
          EXPECT_LT(r, kRi + dx);  // the lattice points within dx of the bore
        }
        EXPECT_NEAR(p.surface_normal[a].dot(p.position[a]) / r, -1.0, 1e-12);
      }
      EXPECT_NEAR(area / (2.0 * M_PI * kRi * kH), 1.0, 1e-12);
    }
  }
}

TEST(RingLayouts, GurneySectionHasTheExactAreas) {
  for (const char* layout : {"cylindrical", "cubic"}) {
    const Parameters p = Parameters::from_string(std::string("set scene = gurney\nset dx = 1e-3\n"
                                                             "set layout = ") +
                                                 layout + "\n");
    const Scene<2> s = build_scene<2>(p);
    double steel = 0, charge = 0;
    for (std::size_t a = 0; a < s.particles.n_real; ++a) {
      (s.particles.role[a] == Role::ring ? steel : charge) += s.particles.mass[a];
    }
    EXPECT_NEAR(steel / (M_PI * (kRo * kRo - kRi * kRi) * 7800.0), 1.0, 1e-9);  // kg per m
    EXPECT_NEAR(charge / (M_PI * kRi * kRi * 1740.0), 1.0, 1e-9);
  }
}

TEST(RingLayouts, UnknownLayoutAndTheOldJitterNamesAreRefused) {
  EXPECT_THROW(scene3("ring", 3e-3, "set layout = glass\n"), InputError);
  EXPECT_THROW(scene3("ring", 3e-3, "set lattice jitter = 0.2\n"), InputError);
}

TEST(NohScene, ColdDiscOfUnitDensityFlowingInwardsAtOneSpeed) {
  const Parameters p = Parameters::from_string("set scene = noh\nset dx = 0.05\n");
  const Scene<2> s = build_scene<2>(p);
  // Annuli [k dx, (k + 1) dx), k < R / dx = 20, fill the disc: mass pi R^2 rho0 = pi.
  double mass = 0;
  for (std::size_t a = 0; a < s.particles.n_real; ++a) {
    mass += s.particles.mass[a];
    const Vec<2>& x = s.particles.position[a];
    const Vec<2>& v = s.particles.velocity[a];
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);              // u0 = 1
    EXPECT_NEAR(v.dot(x) / x.norm(), -1.0, 1e-12);  // radially inwards
    // p0 = 1e-6 = (gamma - 1) rho0 e0, gamma = 5/3: e0 = 1.5e-6
    EXPECT_NEAR(s.particles.specific_energy[a], 1.5e-6, 1e-18);
  }
  EXPECT_NEAR(mass, M_PI, 1e-12);
  // About one particle per dx^2: pi R^2 / dx^2 = 1257.
  EXPECT_NEAR(static_cast<double>(s.particles.n_real) / 1257.0, 1.0, 0.01);
  // The step ceiling: cfl h0 / u0 = 0.3 x 1.2 x 0.05 / 1 = 0.018 s.
  EXPECT_NEAR(s.settings.max_time_step, 0.018, 1e-15);
  EXPECT_NEAR(s.end_time, 0.6, 1e-15);
}

TEST(RubberRingsScene, TwoRingsOfTheAnnulusMassApproachingAtTheirSpeed) {
  const Parameters p = Parameters::from_string("set scene = rubber rings\nset dx = 1e-3\n");
  const Scene<2> s = build_scene<2>(p);
  // E = 1 MPa, nu = 0.3975: K = E / (3 (1 - 2 nu)) = 1.62602 MPa, c0 = sqrt(K / 1000) =
  // 40.324 m/s, v = 0.059 c0 = 2.3791 m/s; each ring rho0 pi (ro^2 - ri^2) = 2.1991 kg.
  const std::size_t n = s.particles.n_real;
  ASSERT_EQ(n % 2, 0u);
  double left_mass = 0, right_mass = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const bool left = s.particles.id[a] < n / 2;
    (left ? left_mass : right_mass) += s.particles.mass[a];
    EXPECT_EQ(s.particles.role[a], Role::ring);
    EXPECT_EQ(s.particles.position[a][0] < 0, left);
    EXPECT_NEAR(s.particles.velocity[a][0], left ? 2.3791 : -2.3791, 1e-4);
    // centres at -+(ro + gap / 2) = -+41 mm; ri <= r < ro
    const double r = std::hypot(s.particles.position[a][0] + (left ? 0.041 : -0.041),
                                s.particles.position[a][1]);
    EXPECT_GE(r, 0.03);
    EXPECT_LT(r, 0.04);
  }
  EXPECT_NEAR(left_mass / 2.1991, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(left_mass, right_mass);
  EXPECT_FALSE(s.settings.gradient_correction);  // the paper's uncorrected gradient
}

}  // namespace
}  // namespace ringfrag::sph
