// "LEf": Lemaitre damage, Eq. 19-20: dD/d eps_p = (1/D_c) (-Y/S)^t; softening C_D (Eq. 25).
#include <cmath>

#include "shared_materials/damage.hpp"

namespace ringfrag {
namespace {

constexpr const char* kName = "LEf";

// Sources of the constants.
constexpr const char* kTypicalExponent = "Lemaitre exponent; typical 1-2 (REFERENCE.md section 2)";
constexpr const char* kCriticalChosen =
    "critical damage; 1 keeps Eq. 19-20 finite under coupling, docs/damage_calibration.md";

constexpr ParameterSpec kStrength = {"S", 29.6e6, 1, 1e12, "Pa", kCalibratedToJcf};
constexpr ParameterSpec kExponent = {"t", 1.0, 0.01, 20, "-", kTypicalExponent};
constexpr ParameterSpec kCritical = {"D_c", 1.0, 1e-3, 1, "-", kCriticalChosen};

/// Lemaitre, Eq. 19-20.
class LemaitreDamage : public DamageModel {
 public:
  static std::vector<ParameterSpec> specs() {
    return {kStrength, kExponent, kCritical, kCouplingExponent};
  }

  explicit LemaitreDamage(const DamageSetting& setting)
      : DamageModel(setting.switches),
        youngs_modulus_(setting.youngs_modulus),
        poisson_ratio_(setting.poisson_ratio) {
    const Scope& s = setting.constants;
    strength_ = s.get(kStrength);
    exponent_ = s.get(kExponent);
    critical_ = s.get(kCritical);
    coupling_ = s.get(kCouplingExponent);
  }

  double critical_damage() const override { return critical_; }
  double softening_factor(double d) const override {
    return coupling_factor(d, critical_, coupling_);
  }
  std::string name() const override { return kName; }

 protected:
  // With sigma_eq and eta constant over the step, Eq. 19-20 read dD/d eps_p = K (1 - D)^(-2t),
  // K = (1/D_c) (sigma_eq^2 R_nu / (2 E S))^t, R_nu = 2/3 (1 + nu) + 3 (1 - 2 nu) eta^2.
  // Integrated exactly over the step: (1 - D_n)^(2t+1) - (1 - D)^(2t+1) = (2t + 1) K d eps_p.
  double evolve(double d, const DamageInput& in, MaterialState&) const override {
    const double nu = poisson_ratio_, eta = in.triaxiality;
    const double r_nu = 2.0 / 3.0 * (1.0 + nu) + 3.0 * (1.0 - 2.0 * nu) * eta * eta;
    const double energy = in.equivalent_stress * in.equivalent_stress * r_nu /
                          (2.0 * youngs_modulus_ * strength_);  // -Y (1 - D)^2 / S
    const double k = std::pow(energy, exponent_) / critical_;
    const double power = 2.0 * exponent_ + 1.0;
    const double remaining = std::pow(1.0 - d, power) - power * k * in.plastic_strain_increment;
    return remaining <= 0 ? 1.0 : 1.0 - std::pow(remaining, 1.0 / power);
  }

 private:
  double youngs_modulus_, poisson_ratio_;
  double strength_, exponent_, critical_, coupling_;
};

const Registration<DamageFactory> kRegistration(damage_registry(), kName, LemaitreDamage::specs(),
                                                Construct<LemaitreDamage>());

}  // namespace
}  // namespace ringfrag
