// "Mie-Gruneisen": the steel EOS (study Section 2.7). Equation numbers (E1)-(E3) refer to the
// comments in this file (the JWL EOS continues at (E6), the ideal gas has (E4)-(E5)).
#include <algorithm>
#include <cmath>
#include <limits>

#include "shared_materials/eos.hpp"

namespace ringfrag {
namespace {

constexpr const char* kName = "Mie-Gruneisen";

// Constants of the steel EOS, subsection "<material>/Mie-Gruneisen".
const ParameterSpec kMgC0 = {
    "c0",  4570.0, 1.0,
    1.0e5, "m/s",  "study Section 2.7 (bulk sound speed, intercept of U_s = c0 + S1 u_p)"};
const ParameterSpec kMgS1 = {"S1", 1.4, 0.0,
                             10.0, "-", "study Section 2.7 (slope of U_s = c0 + S1 u_p)"};
const ParameterSpec kMgGamma0 = {"gamma0", 1.67, 0.0,
                                 10.0,     "-",  "study Section 2.7 (Gruneisen coefficient)"};
const ParameterSpec kMgRho0 = {
    "reference density", 7800.0, 1.0, 1.0e5, "kg/m^3", "study Section 2.7, REFERENCE.md section 2"};

/// Smallest allowed value of the compression denominator 1 - (S1 - 1) mu of (E1). Beyond it
/// (mu > 0.95 / (S1 - 1), i.e. rho > 3.4 rho0 for S1 = 1.4) mu is clamped: the Hugoniot fit has a
/// pole there and no physical state of the ring gets close.
constexpr double kMinCompressionDenominator = 0.05;
/// Floor of the sound speed as a fraction of c0: in deep tension (p + spall) the formula's c^2
/// can become small or negative; c >= 0.1 c0 keeps the CFL time step finite.
constexpr double kMinSoundSpeedFraction = 0.1;

/// LS-DYNA Gruneisen form with a = 0, S2 = S3 = 0; mu = rho/rho0 - 1, E = rho0 e:
///   compression (mu > 0): p = rho0 c0^2 mu [1 + (1 - gamma0/2) mu] / [1 - (S1 - 1) mu]^2
///                             + gamma0 E                                                 (E1)
///   tension (mu <= 0):    p = rho0 c0^2 mu + gamma0 E                                    (E2)
///   c^2 = dp/drho|_e + (p / rho^2) dp/de|_rho,  dp/de|_rho = gamma0 rho0                (E3)
/// (E1) equals the Hugoniot p_H = rho0 U_s u_p, U_s = c0 + S1 u_p, at e_H = u_p^2 / 2.
class MieGruneisenEos : public EquationOfState {
 public:
  MieGruneisenEos(double c0, double s1, double gamma0, double rho0)
      : c0_(c0), s_(s1 - 1.0), gamma0_(gamma0), rho0_(rho0) {
    mu_max_ =
        s_ > 0 ? (1.0 - kMinCompressionDenominator) / s_ : std::numeric_limits<double>::infinity();
  }

  EosState evaluate(double density, double specific_internal_energy) const override {
    const double k = rho0_ * c0_ * c0_;
    const double mu = density / rho0_ - 1.0;
    double cold = 0, dcold_dmu = 0;  // the energy-independent term of (E1)/(E2) and d/dmu
    if (mu > 0) {
      compression(std::min(mu, mu_max_), k, cold, dcold_dmu);
    } else {
      cold = k * mu;  // (E2)
      dcold_dmu = k;
    }
    const double dp_de = gamma0_ * rho0_;
    const double pressure = cold + dp_de * specific_internal_energy;     // gamma0 E, E = rho0 e
    const double dp_drho = dcold_dmu / rho0_;                            // dmu/drho = 1/rho0
    const double c2 = dp_drho + pressure / (density * density) * dp_de;  // (E3)
    const double c_min = kMinSoundSpeedFraction * c0_;
    return {pressure, std::sqrt(std::max(c2, c_min * c_min))};
  }

  double reference_density() const override { return rho0_; }
  std::string name() const override { return kName; }
  bool solid() const override { return true; }

 private:
  /// Cold term of (E1), N / Den^2 with N = mu + (1 - gamma0/2) mu^2, Den = 1 - s mu, s = S1 - 1,
  /// and its slope (N' Den + 2 s N) / Den^3. Past the clamp mu_max the slope at mu_max is kept,
  /// which over-estimates c (safe for the time step).
  void compression(double mu, double k, double& cold, double& dcold_dmu) const {
    const double a = 1.0 - 0.5 * gamma0_;
    const double numerator = mu * (1.0 + a * mu);
    const double denominator = 1.0 - s_ * mu;
    cold = k * numerator / (denominator * denominator);
    dcold_dmu = k * ((1.0 + 2.0 * a * mu) * denominator + 2.0 * s_ * numerator) /
                (denominator * denominator * denominator);
  }

  double c0_, s_, gamma0_, rho0_, mu_max_;
};

std::unique_ptr<EquationOfState> make_mie_gruneisen(const Scope& s) {
  return std::make_unique<MieGruneisenEos>(s.get(kMgC0), s.get(kMgS1), s.get(kMgGamma0),
                                           s.get(kMgRho0));
}

const Registration<EosFactory> kRegistration(eos_registry(), kName,
                                             {kMgC0, kMgS1, kMgGamma0, kMgRho0},
                                             make_mie_gruneisen);

}  // namespace
}  // namespace ringfrag
