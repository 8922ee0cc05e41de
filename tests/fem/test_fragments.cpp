// Fragments of an FE ring (fem/fragments.hpp) on a hand-built ring of elements: a crack of
// eroded elements splits it, the masses and centres are the sums written next to each case,
// and the order of the records does not matter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fem/fragments.hpp"

namespace ringfrag::fem {
namespace {

/// n elements in a closed loop (element i shares faces with i - 1 and i + 1), each of mass
/// 1 + i / 100 kg, at angle 2 pi i / n on the unit circle, moving radially at 1 m/s.
std::vector<ElementPiece> loop(int n) {
  std::vector<ElementPiece> pieces(n);
  for (int i = 0; i < n; ++i) {
    ElementPiece& p = pieces[i];
    p.cell = i;
    p.neighbours = {(i + n - 1) % n, (i + 1) % n, -1, -1, -1, -1};
    p.mass = 1.0 + i / 100.0;
    const double a = 2.0 * M_PI * i / n;
    p.centre = Vector3(std::cos(a), std::sin(a), 0.0);
    p.velocity = p.centre;
  }
  return pieces;
}

TEST(ElementFragments, AnIntactLoopIsOneFragment) {
  const ElementFragmentList f = find_element_fragments(loop(12));
  ASSERT_EQ(f.fragments.size(), 1u);
  // Sum of 1 + i/100 over i = 0..11: 12 + 66/100.
  EXPECT_NEAR(f.fragments[0].mass, 12.66, 1e-12);
  EXPECT_EQ(f.fragments[0].elements, 12u);
  EXPECT_EQ(f.dust_mass, 0.0);
  EXPECT_NEAR(f.ring_mass, 12.66, 1e-12);
}

TEST(ElementFragments, ErodedElementsCutTheLoopAndAreDust) {
  // Eroding elements 0 and 6 of 12 leaves the arcs 1-5 and 7-11.
  std::vector<ElementPiece> pieces = loop(12);
  pieces[0].eroded = pieces[6].eroded = true;
  ElementFragmentList f = find_element_fragments(pieces);
  ASSERT_EQ(f.fragments.size(), 2u);
  // Arc 7-11: 5 + (7+8+9+10+11)/100 = 5.45, heavier than arc 1-5: 5 + 15/100 = 5.15.
  EXPECT_NEAR(f.fragments[0].mass, 5.45, 1e-12);
  EXPECT_NEAR(f.fragments[1].mass, 5.15, 1e-12);
  EXPECT_NEAR(f.dust_mass, 1.00 + 1.06, 1e-12);
  // The arc 1-5 is symmetric about element 3 (angle 90 deg) up to its mass gradient: its centre
  // of mass lies on the y axis side, x = sum m_i cos(a_i) / sum m_i.
  double x = 0, m = 0;
  for (int i = 1; i <= 5; ++i) {
    x += (1.0 + i / 100.0) * std::cos(2.0 * M_PI * i / 12);
    m += 1.0 + i / 100.0;
  }
  EXPECT_NEAR(f.fragments[1].centre[0], x / m, 1e-12);
  EXPECT_NEAR(f.fragments[1].velocity.norm(), f.fragments[1].centre.norm(), 1e-12);
  // A lone intact element between two eroded ones is dust (fewer than 2 elements).
  pieces[2].eroded = true;  // element 1 alone
  f = find_element_fragments(pieces);
  ASSERT_EQ(f.fragments.size(), 2u);
  EXPECT_NEAR(f.dust_mass, 1.00 + 1.06 + 1.02 + 1.01, 1e-12);
}

TEST(ElementFragments, TheOrderOfTheRecordsDoesNotMatter) {
  std::vector<ElementPiece> pieces = loop(40);
  for (int i : {3, 9, 22, 31}) pieces[i].eroded = true;
  const ElementFragmentList a = find_element_fragments(pieces);
  std::shuffle(pieces.begin(), pieces.end(), std::mt19937(5));  // as if gathered from ranks
  const ElementFragmentList b = find_element_fragments(pieces);
  ASSERT_EQ(a.fragments.size(), 4u);
  ASSERT_EQ(b.fragments.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a.fragments[i].mass, b.fragments[i].mass);
    EXPECT_EQ(a.fragments[i].centre, b.fragments[i].centre);
  }
}

}  // namespace
}  // namespace ringfrag::fem
