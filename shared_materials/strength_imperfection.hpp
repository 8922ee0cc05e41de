// Material imperfection: a smooth random field of the local yield strength.
//
// A real ring is not uniform: grain structure, inclusions and heat-treatment gradients make the
// flow stress vary from place to place by a few per cent, and an expanding ring necks where it
// is weakest. The study seeds its fragmentation with random initial damage (Eq. 31), drawn per
// particle; with the coupling of Eq. 25 (c = 0.3) a damage of 0.1 lowers the yield stress by
// only 0.1^(1/c) = 0.05 %, and white noise on the particle scale averages out over a neck's
// length. This field perturbs the yield stress itself, as Wallis, Barton & Nikiforakis (2022)
// do for explosively driven fragmentation (REFERENCE.md section 6; Radioss /PERTURB does the
// same per element). It is a function of the material point's initial position, so an SPH
// particle and an FE quadrature point at the same place see the same material, whatever the
// layout, the mesh, the rank or the thread count.
//
// The field: g(X) = sqrt(2/M) sum_j cos(k_j . X + phi_j), M random Fourier modes with wave
// vectors k_j drawn from N(0, I / l^2) and phases phi_j from U(0, 2 pi) (Rahimi & Recht 2007):
// zero mean, unit variance, and the Gaussian covariance exp(-|X - Y|^2 / (2 l^2)) in the
// ensemble over seeds. The point's yield stress is multiplied by 1 + delta g(X).
#pragma once

#include <cstdint>
#include <vector>

#include "shared_materials/tensor.hpp"

namespace ringfrag {

class StrengthImperfection {
 public:
  StrengthImperfection() = default;  ///< no imperfection: every factor is 1
  /// relative_deviation: delta, the standard deviation of the yield stress over its mean [-];
  /// correlation_length: l of the Gaussian covariance [m]; seed: the material's random seed.
  StrengthImperfection(double relative_deviation, double correlation_length, std::uint64_t seed);

  /// Factor on the yield stress of the material point that starts at `initial_position` [m]:
  /// 1 + delta g(X), bounded below by kSmallestFactor.
  double factor(const Vector3& initial_position) const;
  bool active() const { return relative_deviation_ > 0; }
  double relative_deviation() const { return relative_deviation_; }
  double correlation_length() const { return correlation_length_; }

  static constexpr int kModes = 256;              ///< M: the field's sample standard deviation
                                                  ///< over a large region is within ~5 % of 1
  static constexpr double kSmallestFactor = 0.1;  ///< a guard against delta g < -0.9

 private:
  double relative_deviation_ = 0;
  double correlation_length_ = 1;
  std::vector<Vector3> wave_vectors_;  ///< k_j [1/m]
  std::vector<double> phases_;         ///< phi_j [rad]
};

}  // namespace ringfrag
