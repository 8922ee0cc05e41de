// Smoothing kernels with compact support 2h, selected by name from the case file.
//
//   "cubic spline"  Monaghan & Lattanzio 1985 (M4 B-spline), the SPH default
//   "Wendland C2"   Wendland 1995 (Dehnen & Aly 2012 normalisation), no pairing instability
// W(r, h) = sigma_d / h^d f(q), q = r / h; gradient_factor returns (dW/dr) / r so that
// grad_a W_ab = gradient_factor * (x_a - x_b).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace ringfrag::sph {

enum class KernelType { cubic_spline, wendland_c2 };
KernelType kernel_from_name(const std::string& name);

template <int dim>
class Kernel {
 public:
  explicit Kernel(KernelType type) : type_(type), normalisation_(normalisation(type)) {}

  static constexpr double support_radius_factor() { return 2.0; }  // support = 2 h

  double value(double r, double h) const {
    const double q = r / h;
    return normalisation_ / power(h) * shape(q);
  }

  /// (dW/dr) / r; finite at r = 0 for both kernels.
  double gradient_factor(double r, double h) const {
    const double q = r / h;
    return normalisation_ / (power(h) * h * h) * shape_derivative_over_q(type_, q, 1.0 / q);
  }

  /// gradient_factor of n pairs from their squared distances and smoothing lengths:
  /// out[i] = gradient_factor(sqrt(r2[i]), h[i]), computed in double and stored as Out (the
  /// pair lists keep float: docs/sph.md, "Memory per pair"). One loop per kernel,
  /// without branches, so it vectorises.
  template <class Out>
  void gradient_factors(std::size_t n, const double* __restrict r2, const double* __restrict h,
                        Out* __restrict out) const {
    if (type_ == KernelType::cubic_spline) {
      for (std::size_t i = 0; i < n; ++i)
        out[i] = static_cast<Out>(factor<KernelType::cubic_spline>(r2[i], h[i]));
    } else {
      for (std::size_t i = 0; i < n; ++i)
        out[i] = static_cast<Out>(factor<KernelType::wendland_c2>(r2[i], h[i]));
    }
  }

  /// W(r, h) / W(r_reference, h), without the normalisation (which cancels).
  double ratio(double r, double r_reference, double h) const {
    const double inverse_h = 1.0 / h;
    return shape(r * inverse_h) / shape(r_reference * inverse_h);
  }

  KernelType type() const { return type_; }

  /// f(q) without branches (every piece evaluated, one chosen), for vectorised pair loops.
  template <KernelType type>
  static double shape_without_branches(double q) {
    if constexpr (type == KernelType::cubic_spline) {
      const double t = 2.0 - q;
      const double inner = 1.0 - 1.5 * q * q + 0.75 * q * q * q, outer = 0.25 * t * t * t;
      return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
    } else {
      const double t = 1.0 - 0.5 * q;
      const double f = dim == 1 ? t * t * t * (1.5 * q + 1.0) : t * t * t * t * (2.0 * q + 1.0);
      return q < 2.0 ? f : 0.0;
    }
  }

 private:
  static double power(double h) { return dim == 1 ? h : (dim == 2 ? h * h : h * h * h); }

  static double normalisation(KernelType type) {
    constexpr double pi = 3.14159265358979323846;
    if (type == KernelType::cubic_spline) {
      return dim == 1 ? 2.0 / 3.0 : (dim == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi);
    }
    return dim == 1 ? 5.0 / 8.0 : (dim == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi));
  }

  double shape(double q) const {
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::cubic_spline) {
      if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
      const double t = 2.0 - q;
      return 0.25 * t * t * t;
    }
    const double t = 1.0 - 0.5 * q;
    if (dim == 1) return t * t * t * (1.5 * q + 1.0);  // Wendland C2 in 1D
    return t * t * t * t * (2.0 * q + 1.0);
  }

  /// f'(q) / q, given q and 1 / q. Without branches on q (both pieces are evaluated, then one
  /// is chosen), so that loops over pairs vectorise; the unused piece may be infinite at q = 0,
  /// never returned.
  static double shape_derivative_over_q(KernelType type, double q, double inverse_q) {
    if (type == KernelType::cubic_spline) {
      const double t = 2.0 - q;
      const double inner = -3.0 + 2.25 * q, outer = -0.75 * t * t * inverse_q;
      return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
    }
    const double t = 1.0 - 0.5 * q;
    // 1D: d/dq [t^3 (1.5 q + 1)] = -3 q t^2; 2D/3D: d/dq [t^4 (2 q + 1)] = -5 q t^3
    const double derivative = dim == 1 ? -3.0 * t * t : -5.0 * t * t * t;
    return q < 2.0 ? derivative : 0.0;
  }

  /// One division per pair: x = 1 / (h r) gives 1 / h = r x and 1 / q = h / r = h^2 x (the
  /// loop was bound by its three divisions). r is kept above 1e-100 h so that coincident
  /// particles (a particle on a mirror wall and its ghost) give a finite factor; their
  /// gradient is 0 anyway (x_ab = 0).
  template <KernelType type>
  double factor(double r2, double h) const {
    const double r = std::max(std::sqrt(r2), 1e-100 * h);
    const double x = 1.0 / (h * r);
    const double inverse_h = r * x;
    const double q = r * inverse_h;
    const double scale = inverse_h * inverse_h * power(inverse_h);  // 1 / h^(dim + 2)
    return normalisation_ * scale * shape_derivative_over_q(type, q, h * h * x);
  }

  KernelType type_;
  double normalisation_;  ///< sigma_d
};

}  // namespace ringfrag::sph
