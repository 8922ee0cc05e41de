// The Johnson-Cook family: sigma_y = (A + B eps^n) * rate factor * (1 - T*^m), Eq. 2-4 and 6-7.
//
//   "JC paper", "JC fit"  Johnson-Cook, Eq. 2-4 (Table 1; "JC paper": Johnson & Cook 1983)
//   "CS fit"              Johnson-Cook with the Cowper-Symonds rate term, Eq. 6-7 (Table 1)
#include <algorithm>
#include <cmath>

#include "shared_materials/hardening.hpp"

namespace ringfrag {
namespace {

constexpr const char* kTable1 = "study Table 1";
constexpr const char* kJC1983 = "Johnson & Cook 1983 (4340), REFERENCE.md section 2";

/// One parameter set of the family: its name and the defaults that differ between the sets.
struct JcSet {
  const char* name;
  const char* source;   ///< of A, B, n, m and C
  double A, B, m;       ///< Eq. 2
  bool cowper_symonds;  ///< rate term of Eq. 6 (C_bar, p_bar) instead of Eq. 2 (C)
  double C;             ///< Eq. 2 (JC sets only)
};
constexpr JcSet kJcPaper = {"JC paper", kJC1983, 792e6, 510e6, 1.05, false, 0.014};
constexpr JcSet kJcFit = {"JC fit", kTable1, 880e6, 833e6, 0.75, false, 0.025};
constexpr JcSet kCsFit = {"CS fit", kTable1, 880e6, 830e6, 0.75, true, 0.0};

/// Constants of the JC family in the order of jc_specs(). JC uses C; CS uses C_bar and p_bar.
struct JcConstants {
  double A, B, n, m, C, C_bar, p_bar, reference_rate, room_temperature, melting_temperature;
};

/// Declared constants of a JC or CS set, with that set's Table 1 values as defaults.
std::vector<ParameterSpec> jc_specs(const JcSet& set) {
  std::vector<ParameterSpec> s = {
      {"A", set.A, 0, 1e10, "Pa", set.source},  // yield stress at ambient conditions, Eq. 2
      {"B", set.B, 0, 1e10, "Pa", set.source},  // hardening modulus, Eq. 2
      {"n", 0.26, 0, 5, "-", set.source},       // hardening exponent, Eq. 2
      {"m", set.m, 1e-3, 10, "-", set.source},  // thermal-softening exponent, Eq. 2
  };
  if (set.cowper_symonds) {
    s.push_back({"C_bar", 9e6, 1e-30, 1e30, "1/s", kTable1});  // Eq. 6
    s.push_back({"p_bar", 5, 1e-3, 100, "-", kTable1});        // Eq. 6
  } else {
    s.push_back({"C", set.C, 0, 10, "-", set.source});  // Eq. 2
  }
  s.push_back({"reference strain rate", 1.0, 1e-30, 1e30, "1/s",
               "eps0_dot of Eq. 3; Table 1 is converted to 1 s^-1"});
  s.push_back({"room temperature", 293, 0, 5000, "K", kJC1983});
  s.push_back({"melting temperature", 1793, 1, 5000, "K", kJC1983});
  return s;
}

class JohnsonCook : public HardeningLaw {
 public:
  JohnsonCook(const JcSet& set, const std::vector<double>& v)
      : set_(set.name), cowper_symonds_(set.cowper_symonds) {
    const std::size_t r = cowper_symonds_ ? 6 : 5;  // index after the rate constants
    c_ = {v[0],
          v[1],
          v[2],
          v[3],
          cowper_symonds_ ? 0.0 : v[4],
          cowper_symonds_ ? v[4] : 0.0,
          cowper_symonds_ ? v[5] : 0.0,
          v[r],
          v[r + 1],
          v[r + 2]};
    if (!(c_.melting_temperature > c_.room_temperature)) {
      throw InputError(set_ + ": 'melting temperature' must exceed 'room temperature'");
    }
  }

  double yield_stress(double eps, double rate, double temperature) const override {
    const double strain_term = c_.A + c_.B * std::pow(std::max(eps, 0.0), c_.n);
    return strain_term * rate_factor(rate) * thermal_factor(temperature);
  }

  std::string name() const override { return set_; }

  std::vector<double> constants() const override {
    std::vector<double> out = {c_.A, c_.B, c_.n, c_.m};
    if (cowper_symonds_) {
      out.insert(out.end(), {c_.C_bar, c_.p_bar});
    } else {
      out.push_back(c_.C);
    }
    out.insert(out.end(), {c_.reference_rate, c_.room_temperature, c_.melting_temperature});
    return out;
  }

 private:
  double rate_factor(double rate) const {
    const double normalised = rate / c_.reference_rate;                                 // Eq. 3
    if (cowper_symonds_) return 1.0 + std::pow(normalised / c_.C_bar, 1.0 / c_.p_bar);  // Eq. 6
    // Eq. 2. Below the reference rate the factor is 1 (Abaqus' convention), which makes the
    // quasi-static curve A + B eps^n as in the study's static fit, Eq. 29.
    return normalised > 1.0 ? 1.0 + c_.C * std::log(normalised) : 1.0;
  }

  double thermal_factor(double temperature) const {
    const double homologous =
        (temperature - c_.room_temperature) / (c_.melting_temperature - c_.room_temperature);
    if (homologous <= 0) return 1.0;  // Eq. 4: at or below room temperature no softening
    if (homologous >= 1) return 0.0;  // molten
    return 1.0 - std::pow(homologous, c_.m);
  }

  std::string set_;
  bool cowper_symonds_;
  JcConstants c_;
};

/// Registers one set of the family under its name.
struct JcRegistration : Registration<HardeningFactory> {
  explicit JcRegistration(const JcSet& set)
      : Registration(hardening_registry(), set.name, jc_specs(set),
                     [set](const std::vector<double>& constants) {
                       return std::make_unique<JohnsonCook>(set, constants);
                     }) {}
};
const JcRegistration kRegisterJcPaper(kJcPaper);
const JcRegistration kRegisterJcFit(kJcFit);
const JcRegistration kRegisterCsFit(kCsFit);

}  // namespace
}  // namespace ringfrag
