// The random Fourier modes of the strength imperfection field.
#include "shared_materials/strength_imperfection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared_materials/initial_damage.hpp"

namespace ringfrag {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Keys the field's random numbers apart from the initial damage's (which hash the point id
/// with the same seed): the modes use ids from here on.
constexpr std::uint64_t kModeKey = 0x5354524e47000000ULL;  // "STRNG"

/// Standard normal number from two uniform ones (Box-Muller).
double normal(std::uint64_t seed, std::uint64_t id) {
  const double u1 = 1.0 - uniform_hash(seed, 2 * id);  // (0, 1]: the log is finite
  const double u2 = uniform_hash(seed, 2 * id + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

}  // namespace

StrengthImperfection::StrengthImperfection(double relative_deviation, double correlation_length,
                                           std::uint64_t seed)
    : relative_deviation_(relative_deviation), correlation_length_(correlation_length) {
  if (!(relative_deviation >= 0) || !(correlation_length > 0)) {
    throw std::invalid_argument(
        "strength imperfection: the relative deviation must be >= 0 and the correlation length "
        "> 0");
  }
  if (relative_deviation == 0) return;
  wave_vectors_.resize(kModes);
  phases_.resize(kModes);
  for (int j = 0; j < kModes; ++j) {
    const std::uint64_t id = kModeKey + 4ull * j;
    for (int d = 0; d < 3; ++d) wave_vectors_[j][d] = normal(seed, id + d) / correlation_length;
    phases_[j] = 2.0 * kPi * uniform_hash(seed, id + 3);
  }
}

double StrengthImperfection::factor(const Vector3& initial_position) const {
  if (!active()) return 1.0;
  double sum = 0;
  for (int j = 0; j < kModes; ++j)
    sum += std::cos(wave_vectors_[j].dot(initial_position) + phases_[j]);
  const double g = std::sqrt(2.0 / kModes) * sum;
  return std::max(kSmallestFactor, 1.0 + relative_deviation_ * g);
}

}  // namespace ringfrag
