// The element failure rule (fem/erosion.hpp) on the eight points of an element in uniaxial
// tension, each point's damage from the library's Johnson-Cook 1985 model: the element must
// erode exactly when the chosen number of its points have failed, at the plastic strain the
// hand calculation below gives.
#include <gtest/gtest.h>

#include "fem/erosion.hpp"
#include "shared_materials/damage.hpp"

namespace ringfrag::fem {
namespace {

TEST(Erosion, AnElementErodesWhenTheChosenNumberOfItsPointsHaveFailed) {
  std::array<MaterialState, kPoints> points;
  for (int failed = 0; failed <= kPoints; ++failed) {
    for (int q = 0; q < kPoints; ++q) points[q].failed = q < failed;
    for (int rule = 1; rule <= kPoints; ++rule) {
      EXPECT_EQ(failed_point_count(points), failed);
      EXPECT_EQ(erodes_by_failure(points, rule), failed >= rule)
          << failed << " failed points, rule " << rule;
    }
  }
}

TEST(Erosion, OnlyThePointsTheElementUsesCount) {
  // A one-point element uses point 0 only: the states behind it never fail the element.
  std::array<MaterialState, kPoints> points;
  for (int q = 1; q < kPoints; ++q) points[q].failed = true;
  EXPECT_EQ(failed_point_count(points, 1), 0);
  EXPECT_FALSE(erodes_by_failure(points, 1, 1));
  points[0].failed = true;
  EXPECT_EQ(failed_point_count(points, 1), 1);
  EXPECT_TRUE(erodes_by_failure(points, 1, 1));
}

TEST(Erosion, TensileBarErodesAtTheStrainOfItsNthFailedPoint) {
  // Johnson-Cook 1985 fracture strain in uniaxial tension (eta = 1/3), quasi-static (rate* < 1
  // counts as 1), room temperature: eps_f = D1 + D2 exp(D3 / 3)
  //   = 0.05 + 3.44 exp(-2.12 / 3) = 0.05 + 3.44 * 0.493286 = 1.746903.
  // Point q starts with damage D0_q = 0.02 q and accumulates dD = d eps_p / eps_f, so it fails
  // (D = D_c = 1) at eps_p = (1 - 0.02 q) eps_f: point 7 first, point 0 last. With the rule
  // "N failed points" the element erodes when point 8 - N fails, at
  //   eps_p* = (1 - 0.02 (8 - N)) eps_f,  e.g. N = 1: 0.86 eps_f = 1.502337,
  //   N = 8: eps_f = 1.746903.
  const Parameters p = Parameters::from_string(
      "subsection steel\nsubsection damage\nset D1 = 0.05\nset D2 = 3.44\nset D3 = -2.12\n"
      "set D4 = 0.002\nset D5 = 0.61\nend\nend\n");
  const Scope steel(p, "steel");
  const auto damage = make_damage("JCf", steel.sub("damage"), steel, 212e9, 0.29);
  const double eps_f = 1.746903, increment = 1e-4, stress = 1e9;
  for (int rule = 1; rule <= kPoints; ++rule) {
    std::array<MaterialState, kPoints> points;
    for (int q = 0; q < kPoints; ++q) points[q].damage = 0.02 * q;
    double eroded_at = -1;
    for (int n = 1; n <= 20000 && eroded_at < 0; ++n) {
      for (MaterialState& s : points) {
        s.plastic_work += stress * increment;
        damage->accumulate({increment, n * increment, 1e-3, stress, 1.0 / 3.0, 293, s.plastic_work},
                           s);
      }
      if (erodes_by_failure(points, rule)) {
        eroded_at = n * increment;
        EXPECT_EQ(failed_point_count(points), rule) << "rule " << rule;
      }
    }
    const double expected = (1 - 0.02 * (kPoints - rule)) * eps_f;
    EXPECT_NEAR(eroded_at, expected, 1.5 * increment) << "rule " << rule;
  }
}

}  // namespace
}  // namespace ringfrag::fem
