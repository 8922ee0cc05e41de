// The recorded products' load (sph/diagnostics.hpp): the bore's and the end faces' equivalent
// pressures from given pair forces, against hand calculations on a few particles.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/diagnostics.hpp"

namespace ringfrag::sph {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Ring particles at (r, 0, z) (polar angle 0: the radial direction is x).
Particles<3> ring_at(const std::vector<std::array<double, 2>>& r_z) {
  Particles<3> p;
  std::uint64_t id = 0;
  for (const auto& [r, z] : r_z) {
    p.add(Vec<3>(r, 0, z), Vec<3>::Zero(), 1.0, 7800, 0, 1e-3, 0, Role::ring, id++,
          MaterialState{});
  }
  p.n_real = p.position.size();
  return p;
}

TEST(RecordedLoading, BorePressureIsTheRadialForceOverTheReplayedArea) {
  // dx = 1 mm; particles at z = 0.5 and 1.5 mm: bins [0, 1), [1, 2) mm. Bore radii 20 and 21 mm.
  Particles<3> p = ring_at({{0.020, 0.5e-3}, {0.022, 0.5e-3}, {0.021, 1.5e-3}});
  const BoreBins bins = bore_bins(p, 1e-3);
  ASSERT_EQ(bins.count, 2);
  EXPECT_NEAR(bins.width, 1e-3, 1e-15);
  // Radial forces 3 kN + 1 kN in bin 0 (an axial part is not radial), 2 kN in bin 1.
  const std::vector<Vec<3>> force = {Vec<3>(3e3, 0, 5e3), Vec<3>(1e3, 0, 0), Vec<3>(2e3, 0, 0)};
  // The bore expands: bin 0's innermost particle from 20 to 25 mm (stretch 1.25).
  p.position[0][0] = 0.025;
  p.position[1][0] = 0.026;
  const double a = 0.019;  // the ring's inner radius
  const std::vector<double> pressure = bore_load_profile(p, force, bins, a);
  EXPECT_NEAR(pressure[0], 4e3 / (2 * kPi * a * 1e-3 * 1.25), 1e-6 * pressure[0]);
  EXPECT_NEAR(pressure[1], 2e3 / (2 * kPi * a * 1e-3 * 1.0), 1e-6 * pressure[1]);
}

TEST(RecordedLoading, EndPressuresAreTheAxialForcesIntoTheRingOverTheAnnulus) {
  // Ring z from 0.5 to 9.5 mm at dx = 1 mm: bins over [0, 10) mm, the halves part at 5 mm.
  Particles<3> p = ring_at({{0.0207, 0.5e-3}, {0.0249, 9.5e-3}, {0.0212, 0.5e-3}});
  const BoreBins bore = bore_bins(p, 1e-3);
  const EndBins bins = end_bins(bore, 0.019, 0.0285, 1e-3);
  EXPECT_NEAR(bins.z_middle, 5e-3, 1e-12);
  EXPECT_NEAR(bins.r_lower, 0.0095, 1e-15);
  // Lower end: +z pushes into the ring (+1 kN and +0.5 kN at 20.7 and 21.2 mm, both in the bin
  // [20.5, 21.5) mm); upper end: -z pushes into it (-2 kN at 24.9 mm, bin [24.5, 25.5) mm).
  const std::vector<Vec<3>> force = {Vec<3>(0, 0, 1e3), Vec<3>(7e3, 0, -2e3), Vec<3>(0, 0, 0.5e3)};
  const auto [lower, upper] = end_load_profiles(p, force, bins);
  const int k_lower = 11, k_upper = 15;  // (20.5 - 9.5) / 1, (24.5 - 9.5) / 1
  EXPECT_NEAR(bins.centre(k_lower), 0.0210, 1e-12);
  EXPECT_NEAR(bins.centre(k_upper), 0.0250, 1e-12);
  EXPECT_NEAR(lower[k_lower], 1.5e3 / (2 * kPi * 0.0210 * 1e-3), 1e-6 * lower[k_lower]);
  EXPECT_NEAR(upper[k_upper], 2e3 / (2 * kPi * 0.0250 * 1e-3), 1e-6 * upper[k_upper]);
  double others = 0;
  for (int k = 0; k < bins.count; ++k) {
    if (k != k_lower) others += std::fabs(lower[k]);
    if (k != k_upper) others += std::fabs(upper[k]);
  }
  EXPECT_EQ(others, 0.0);
}

}  // namespace
}  // namespace ringfrag::sph

namespace ringfrag::sph {
namespace {

TEST(RecordedLoading, RingLoadIsEachCellsForceOverItsMassWhereTheMaterialStarted) {
  // Ring 19-22 mm x 0-2 mm at dx = 1 mm: 3 x 2 cells. Masses 1 kg each (ring_at).
  Particles<3> p = ring_at({{0.0195, 0.5e-3}, {0.0196, 0.6e-3}, {0.0215, 1.5e-3}});
  const SectionCells cells = section_cells(0.019, 0.022, 2e-3, 1e-3);
  ASSERT_EQ(cells.n_r, 3);
  ASSERT_EQ(cells.n_z, 2);
  // The cells follow the material: particle 0 has moved radially to 30 mm and axially to 3 mm
  // (outside the section) and to the polar angle 90 degrees, where the radial direction is +y.
  p.position[0] = Vec<3>(0, 0.030, 3e-3);
  const std::vector<Vec<3>> force = {Vec<3>(5, 4e3, 1e3), Vec<3>(2e3, 0, -3e3), Vec<3>(6e3, 0, 0)};
  const std::vector<double> g = ring_load_profile(p, force, cells);
  ASSERT_EQ(g.size(), 12u);
  // Cell (0, 0) holds particles 0 and 1 (2 kg): radial (4 + 2) kN, axial (1 - 3) kN.
  EXPECT_NEAR(g[0], 6e3 / 2, 1e-9);
  EXPECT_NEAR(g[1], -2e3 / 2, 1e-9);
  // Cell (2, 1) = index 2 * 2 + 1 holds particle 2: 6 kN over 1 kg.
  EXPECT_NEAR(g[2 * 5], 6e3, 1e-9);
  EXPECT_EQ(g[2 * 5 + 1], 0.0);
  double others = 0;
  for (int c : {1, 2, 3, 4}) others += std::fabs(g[2 * c]) + std::fabs(g[2 * c + 1]);
  EXPECT_EQ(others, 0.0);  // cells without particles: 0
  EXPECT_NEAR(cells.r_centre(5), 0.0215, 1e-15);
  EXPECT_NEAR(cells.z_centre(5), 1.5e-3, 1e-15);
}

}  // namespace
}  // namespace ringfrag::sph
