// The yield-stress imperfection field: its statistics against the Gaussian covariance it is
// built to have, and its effect on the return mapping.
#include <gtest/gtest.h>

#include <cmath>

#include "shared_materials/strength_imperfection.hpp"
#include "test_support.hpp"

namespace ringfrag {
namespace {

/// Spatial mean of g(X) g(X + lag) over a cube of side 40 l (one realisation: the field is
/// ergodic, its spatial average over a large region tends to the ensemble value). g = (f - 1) /
/// delta.
struct Moments {
  double mean = 0, variance = 0, covariance = 0;
};
Moments spatial_moments(const StrengthImperfection& field, const Vector3& lag) {
  const double l = field.correlation_length(), delta = field.relative_deviation();
  const int n = 24;  // points per side, 1.74 l apart
  Moments m;
  double count = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const Vector3 x = (40.0 * l / n) * Vector3(i + 0.37, j + 0.61, k + 0.13);
        const double g = (field.factor(x) - 1.0) / delta;
        const double g_lag = (field.factor(x + lag) - 1.0) / delta;
        m.mean += g;
        m.variance += g * g;
        m.covariance += g * g_lag;
        count += 1;
      }
    }
  }
  m.mean /= count;
  m.variance = m.variance / count - m.mean * m.mean;
  m.covariance = m.covariance / count - m.mean * m.mean;
  return m;
}

TEST(StrengthImperfection, HasUnitVarianceAndTheGaussianCovariance) {
  // Ensemble: E[g] = 0, E[g^2] = 1, E[g(X) g(X + r)] = exp(-r^2 / (2 l^2)); with M = 256 modes
  // one realisation's spatial covariance scatters about it by ~ 1/sqrt(2 M) = 0.044.
  const StrengthImperfection field(0.03, 2e-3, 11);
  const Moments at_one_length = spatial_moments(field, Vector3(2e-3, 0, 0));
  EXPECT_NEAR(at_one_length.mean, 0.0, 0.05);
  EXPECT_NEAR(at_one_length.variance, 1.0, 0.1);
  EXPECT_NEAR(at_one_length.covariance, std::exp(-0.5), 0.1);  // 0.607
  const Moments at_two_lengths = spatial_moments(field, Vector3(0, 2.8e-3, 2.8e-3));
  EXPECT_NEAR(at_two_lengths.covariance, std::exp(-2.0), 0.1);  // |r| = 2 l: 0.135
}

TEST(StrengthImperfection, DependsOnPlaceAndSeedOnly) {
  const StrengthImperfection a(0.05, 1e-3, 3), b(0.05, 1e-3, 3), other_seed(0.05, 1e-3, 4);
  const Vector3 x(0.021, -0.004, 0.003);
  EXPECT_EQ(a.factor(x), b.factor(x));
  EXPECT_NE(a.factor(x), other_seed.factor(x));
  EXPECT_EQ(StrengthImperfection().factor(x), 1.0);
  // Neighbouring points far closer than l see nearly the same material.
  EXPECT_NEAR(a.factor(x + Vector3(1e-5, 0, 0)), a.factor(x), 0.05 * 0.05);
}

TEST(StrengthImperfection, ScalesTheYieldStressOfThePoint) {
  // Perfectly plastic, rate- and temperature-independent steel (B = C = 0, isothermal):
  // after yielding in shear the point's equivalent stress is f A, with A = 880 MPa and f the
  // factor of the field at the point's initial place.
  const auto m = test::steel(
      "set hardening = JC fit\nset heating = isothermal\nset strength variation = 0.05\n"
      "set strength correlation length = 1e-3\n"
      "subsection hardening\nset B = 0\nset C = 0\nend\n");
  for (const Vector3& x : {Vector3(0, 0, 0), Vector3(0.02, 0.01, 0.005)}) {
    MaterialState state = m->initial_state(0, x);
    DeformationStep step;
    step.rate_of_deformation(0, 1) = step.rate_of_deformation(1, 0) = 1e4;
    step.dt = 1e-7;
    step.density = 7800;
    StressUpdate out;
    for (int n = 0; n < 50; ++n) out = m->update(step, state);
    const double factor = StrengthImperfection(0.05, 1e-3, 1).factor(x);  // seed 1: default
    EXPECT_NE(factor, 1.0);
    EXPECT_NEAR(out.equivalent_stress, factor * 880e6, 1e-6 * 880e6);
  }
}

}  // namespace
}  // namespace ringfrag
