// "RK": the Rusinek-Klepaczko hardening law, Eq. 8-14 (Table 2), "log" read as log10
// (REFERENCE.md errata 4).
#include <algorithm>
#include <cmath>

#include "shared_materials/hardening.hpp"

namespace ringfrag {
namespace {

constexpr const char* kName = "RK";

enum RkIndex {
  kB0,
  kN0,
  kEps0,
  kD1,
  kNu,
  kSigma0,
  kMrk,
  kD2,
  kThetaStar,
  kTm,
  kRateMax,
  kRateMin,
  kRkCount
};

std::vector<ParameterSpec> rk_specs() {
  return {
      {"B0", 1600e6, 0, 1e11, "Pa", "plasticity modulus at 0 K, Eq. 13 (Table 2)"},
      {"n0", 0.12, 0, 5, "-", "strain-hardening exponent at 0 K, Eq. 14 (Table 2)"},
      {"eps0", 0.018, 0, 1, "-", "strain offset, Eq. 10 (Table 2)"},
      {"D1", 0.49, 0, 10, "-", "D~1 of Eq. 11 (Table 2)"},
      {"nu", 0.225, 0, 5, "-", "temperature sensitivity, Eq. 13 (Table 2)"},
      {"sigma0_star", 352e6, 0, 1e11, "Pa", "effective stress at 0 K, Eq. 11 (Table 2)"},
      {"m", 1.10, 1e-3, 10, "-", "exponent of Eq. 11 (Table 2)"},
      {"D2", 0.0108, 0, 10, "-", "D~2 of Eq. 14 (Table 2)"},
      {"theta_star", 0.59, 0, 10, "-", "T_ch / T_m of Eq. 9 (Table 2, errata 5)"},
      {"melting temperature", 1600, 1, 5000, "K", "T_m of Eq. 9-14 (Table 2)"},
      {"maximum strain rate", 1e7, 1e-30, 1e30, "1/s", "rate_max of Eq. 11, 13 (Table 2)"},
      {"minimum strain rate", 1e-5, 1e-30, 1e30, "1/s", "rate_min of Eq. 12, 14 (Table 2)"},
  };
}

class RusinekKlepaczko : public HardeningLaw {
 public:
  explicit RusinekKlepaczko(std::vector<double> c) : c_(std::move(c)) {
    if (!(c_[kRateMax] > c_[kRateMin])) {
      throw InputError("RK: 'maximum strain rate' must exceed 'minimum strain rate'");
    }
  }

  double yield_stress(double eps, double rate, double temperature) const override {
    const double t = std::max(temperature, 1.0) / c_[kTm];  // T / T_m; T >= 1 K
    const double r = std::clamp(rate, c_[kRateMin], c_[kRateMax]);
    const double log_max = std::log10(c_[kRateMax] / r);
    const double log_min = std::log10(r / c_[kRateMin]);
    // Eq. 13; at r = rate_max the bracket is 0: B is bounded by evaluating it just below.
    const double b = c_[kB0] * std::pow(std::max(t * log_max, 1e-6), -c_[kNu]);
    const double n = std::max(0.0, c_[kN0] * (1.0 - c_[kD2] * t * log_min));  // Eq. 14, n >= 0
    const double internal = b * std::pow(c_[kEps0] + std::max(eps, 0.0), n);  // Eq. 10
    const double activation = std::max(0.0, 1.0 - c_[kD1] * t * log_max);
    const double effective = c_[kSigma0] * std::pow(activation, c_[kMrk]);  // Eq. 11, >= 0
    return elastic_modulus_factor(temperature) * (internal + effective);    // Eq. 8
  }

  double elastic_modulus_factor(double temperature) const override {  // Eq. 9
    const double t = std::max(temperature, 1.0);
    const double tm = c_[kTm];
    return std::max(0.0, 1.0 - t / tm * std::exp(c_[kThetaStar] * (1.0 - tm / t)));
  }

  std::string name() const override { return kName; }
  std::vector<double> constants() const override { return c_; }

 private:
  std::vector<double> c_;  // indexed by RkIndex
};

const Registration<HardeningFactory> kRegistration(hardening_registry(), kName, rk_specs(),
                                                   Construct<RusinekKlepaczko>());

}  // namespace
}  // namespace ringfrag
