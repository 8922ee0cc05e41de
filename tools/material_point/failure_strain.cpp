#include "tools/material_point/failure_strain.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace ringfrag {

double failure_plastic_strain(const Material& material, const PathSettings& path) {
  PathSettings settings = path;
  settings.stop_at_failure = true;
  const auto samples = drive_material_point(material, settings);
  if (samples.size() < 2 || !samples.back().failed) return std::numeric_limits<double>::quiet_NaN();
  const PathSample& before = samples[samples.size() - 2];
  const PathSample& after = samples.back();
  const double critical = material.damage()->critical_damage();
  // Damage is monotone within the step: interpolate the plastic strain where D reached D_c.
  // The failing sample's own damage is clamped to D_c; its increment is extrapolated from the
  // previous step's damage rate per unit plastic strain.
  const double d_strain = after.plastic_strain - before.plastic_strain;
  if (samples.size() < 3 || d_strain <= 0) return after.plastic_strain;
  const PathSample& earlier = samples[samples.size() - 3];
  const double rate = (before.damage - earlier.damage) /
                      std::fmax(before.plastic_strain - earlier.plastic_strain, 1e-300);
  if (rate <= 0) return after.plastic_strain;
  return std::fmin(after.plastic_strain, before.plastic_strain + (critical - before.damage) / rate);
}

FailureStrainFit match_failure_strain(const Parameters& base, const std::string& material,
                                      const std::string& entry, double lower, double upper,
                                      double target, const PathSettings& path, double tolerance) {
  auto strain_at = [&](double value) {
    Parameters p = base;
    std::ostringstream text;
    text.precision(17);
    text << value;
    p.set(entry, text.str());
    const double eps = failure_plastic_strain(*make_material(Scope(p, material)), path);
    return std::isnan(eps) ? std::numeric_limits<double>::infinity() : eps;
  };
  double lo = lower, hi = upper;
  const double f_lo = strain_at(lo) - target, f_hi = strain_at(hi) - target;
  if (!(f_lo * f_hi < 0)) {
    std::ostringstream m;
    m << "match_failure_strain: '" << entry << "' in [" << lower << ", " << upper
      << "] does not bracket the target failure strain " << target << " (failure strains "
      << f_lo + target << " and " << f_hi + target << ")";
    throw InputError(m.str());
  }
  FailureStrainFit fit{};
  for (fit.iterations = 1; fit.iterations <= 200; ++fit.iterations) {
    const double mid = std::sqrt(lo * hi);
    const double f = strain_at(mid) - target;
    fit.value = mid;
    fit.failure_strain = f + target;
    if (std::fabs(f) <= tolerance) break;
    if ((f < 0) == (f_lo < 0))
      lo = mid;
    else
      hi = mid;
  }
  return fit;
}

}  // namespace ringfrag
