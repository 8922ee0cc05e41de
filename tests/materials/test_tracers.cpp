// The tracers both solvers write (run_support/tracers.hpp): the filter's shape, the weighted
// mean of its members, and a mean that does not depend on the order the ranks hand them in.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "run_support/tracers.hpp"

namespace ringfrag {
namespace {

TEST(Tracers, FilterIsTheCubicSplinesShape) {
  // Hand values of 1 - 1.5 q^2 + 0.75 q^3 (q < 1) and 0.25 (2 - q)^3 (1 <= q < 2).
  const double l = 1.5e-3;
  EXPECT_DOUBLE_EQ(tracer_filter_weight(0, l), 1.0);
  EXPECT_DOUBLE_EQ(tracer_filter_weight(0.5 * l, l), 1 - 0.375 + 0.09375);
  EXPECT_DOUBLE_EQ(tracer_filter_weight(l, l), 0.25);
  EXPECT_NEAR(tracer_filter_weight(1.5 * l, l), 0.03125, 1e-15);  // q = 1.5 rounds
  EXPECT_EQ(tracer_filter_weight(2 * l, l), 0.0);
  EXPECT_EQ(tracer_filter_weight(3 * l, l), 0.0);
}

TEST(Tracers, StateIsTheMembersWeightedMean) {
  // Tracer 1: weights 1 and 3, hoop stress 2 and 6 MPa, radii 20 and 24 mm: (2 + 18) / 4 = 5 MPa
  // at (20 + 72) / 4 = 23 mm. Tracer 0 has no member left: zeros.
  std::vector<TracerRecord> records(2);
  records[0] = {1, 7, 1.0, {0.020, 0, 2e6, 0, 0, 0.1, 300, 0}};
  records[1] = {1, 3, 3.0, {0.024, 0, 6e6, 0, 0, 0.5, 400, 0}};
  const auto states = average_tracer_records(records);
  EXPECT_DOUBLE_EQ(states[1].hoop_stress, 5e6);
  EXPECT_DOUBLE_EQ(states[1].radius, 0.023);
  EXPECT_DOUBLE_EQ(states[1].plastic_strain, 0.4);
  EXPECT_DOUBLE_EQ(states[1].temperature, 375);
  EXPECT_EQ(states[0].radius, 0.0);
  EXPECT_EQ(states[0].hoop_stress, 0.0);
}

TEST(Tracers, MeanDoesNotDependOnTheOrderOfTheRecords) {
  // The ranks hand in their members in any order; the sum runs in (tracer, key) order, so the
  // bits are the same (values of very different size, whose sum depends on the order).
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> exponent(-8, 8);
  std::vector<TracerRecord> records;
  for (int t = 0; t < kTracers; ++t) {
    for (std::uint64_t key = 0; key < 50; ++key) {
      TracerRecord r{t, key * 7919 % 101, std::pow(10.0, exponent(random)), {}};
      for (double& f : r.fields) f = std::pow(10.0, exponent(random));
      records.push_back(r);
    }
  }
  const auto reference = average_tracer_records(records);
  for (int shuffle = 0; shuffle < 5; ++shuffle) {
    std::shuffle(records.begin(), records.end(), random);
    const auto states = average_tracer_records(records);
    for (int t = 0; t < kTracers; ++t) {
      const auto a = reference[t].fields(), b = states[t].fields();
      for (int k = 0; k < TracerState::kFields; ++k) EXPECT_EQ(a[k], b[k]);
    }
  }
}

TEST(Tracers, FilterOnALatticeIsCentredOnAnInteriorTarget) {
  // Equal masses on a cubic lattice of spacing l (the SPH ring at the default dx), the target
  // off the lattice points: the tracer reports the members' weighted centroid, which for a
  // symmetric filter lies on an interior target up to the lattice's discreteness. Bound: 1 % of
  // l (measured 0.2 %), against the 0.8 mm (half of l) by which the nearest particle could miss it.
  const double l = 1.5e-3;
  const TracerTarget target{"t", 0.0238, 0.3, 0.00475};
  const double tx = target.radius * std::cos(target.angle),
               ty = target.radius * std::sin(target.angle);
  double w_sum = 0, x_sum = 0, y_sum = 0, z_sum = 0;
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) {
      for (int k = -4; k <= 4; ++k) {
        const double x = std::round(tx / l) * l + i * l, y = std::round(ty / l) * l + j * l,
                     z = std::round(target.height / l) * l + k * l;
        const double w = tracer_filter_weight(distance_to(target, x, y, z), l);
        w_sum += w, x_sum += w * x, y_sum += w * y, z_sum += w * z;
      }
    }
  }
  EXPECT_NEAR(x_sum / w_sum, tx, 0.01 * l);
  EXPECT_NEAR(y_sum / w_sum, ty, 0.01 * l);
  EXPECT_NEAR(z_sum / w_sum, target.height, 0.01 * l);
}

}  // namespace
}  // namespace ringfrag
