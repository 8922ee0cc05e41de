// Kernels: normalisation (integral of W = 1), gradient consistent with the value, support 2h.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shared_materials/parameters.hpp"
#include "sph/kernel.hpp"

namespace ringfrag::sph {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Integral of W over space by the radial quadrature (midpoint rule, 20000 shells).
template <int dim>
double integral(const Kernel<dim>& w, double h) {
  const int n = 20000;
  const double dr = 2.0 * h / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    const double shell = dim == 1 ? 2.0 : (dim == 2 ? 2 * kPi * r : 4 * kPi * r * r);
    sum += w.value(r, h) * shell * dr;
  }
  return sum;
}

template <int dim>
void check_kernel(KernelType type) {
  const Kernel<dim> w(type);
  const double h = 0.37;
  EXPECT_NEAR(integral(w, h), 1.0, 1e-6) << dim << "D";
  EXPECT_EQ(w.value(2.0 * h, h), 0.0);
  EXPECT_EQ(w.gradient_factor(2.0 * h + 1e-12, h), 0.0);
  // gradient_factor = (dW/dr) / r against a central difference of the value
  for (double q : {0.3, 0.9, 1.1, 1.7}) {
    const double r = q * h, e = 1e-6 * h;
    const double dwdr = (w.value(r + e, h) - w.value(r - e, h)) / (2 * e);
    EXPECT_NEAR(w.gradient_factor(r, h) * r, dwdr, 1e-6 * std::fabs(dwdr) + 1e-9) << q;
  }
  // The batched form (used per neighbour list) gives the same numbers, including r = 0 and
  // beyond the support, with the output written over the smoothing lengths.
  const std::vector<double> r = {0.0, 0.1 * h, 0.99 * h, h, 1.5 * h, 2.0 * h, 3.0 * h};
  std::vector<double> r2, smoothing, factors(r.size());
  for (double x : r) {
    r2.push_back(x * x);
    smoothing.push_back(h);
  }
  w.gradient_factors(r.size(), r2.data(), smoothing.data(), factors.data());
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_DOUBLE_EQ(factors[i], w.gradient_factor(r[i], h)) << r[i] / h;
  }
}

TEST(Kernel, CubicSplineIsNormalisedAndConsistent) {
  check_kernel<1>(KernelType::cubic_spline);
  check_kernel<2>(KernelType::cubic_spline);
  check_kernel<3>(KernelType::cubic_spline);
}

TEST(Kernel, WendlandC2IsNormalisedAndConsistent) {
  check_kernel<1>(KernelType::wendland_c2);
  check_kernel<2>(KernelType::wendland_c2);
  check_kernel<3>(KernelType::wendland_c2);
}

TEST(Kernel, UnknownNameListsTheKernels) {
  try {
    kernel_from_name("gaussian");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'cubic spline', 'Wendland C2'"), std::string::npos);
  }
}

}  // namespace
}  // namespace ringfrag::sph
