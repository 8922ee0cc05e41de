// "DRf": Dolinski-Rittel damage, Eq. 21-24: damage grows with plastic work once eps_p >= eps_crit,
// dD = dW / (W_frac - W_crit); softening 1 - D^b (Eq. 22); fails at D_c (0.99).
// History: W_crit, the plastic work when eps_p first reached eps_crit, in damage_variables.
#include <algorithm>
#include <cmath>

#include "shared_materials/damage.hpp"

namespace ringfrag {
namespace {

constexpr const char* kName = "DRf";

// Sources of the constants.
constexpr const char* kOnsetChosen =
    "onset plastic strain of Eq. 21 (chosen, docs/damage_calibration.md)";
constexpr const char* kExponentChosen = "softening exponent of Eq. 22 (chosen)";
constexpr const char* kFailureDamage =
    "failure damage: with the stress softened by 1 - D^b, D reaches 1 only asymptotically "
    "(docs/damage_calibration.md)";

constexpr ParameterSpec kOnsetStrain = {"eps_crit", 1.0, 0, 100, "-", kOnsetChosen};
constexpr ParameterSpec kFractureWork = {"W_frac", 2.06e9, 0, 1e13, "J/m^3", kCalibratedToJcf};
constexpr ParameterSpec kSofteningExponent = {"b", 2.0, 1e-3, 100, "-", kExponentChosen};
constexpr ParameterSpec kCritical = {"D_c", 0.99, 1e-3, 1, "-", kFailureDamage};

/// damage_variables[kOnsetWork]: W_crit of Eq. 21 [J/m^3]; negative until eps_p reaches eps_crit.
constexpr std::size_t kOnsetWork = 0;
constexpr double kNoOnsetYet = -1;

/// Dolinski-Rittel, Eq. 21-24.
class DolinskiRittelDamage : public DamageModel {
 public:
  static std::vector<ParameterSpec> specs() {
    return {kOnsetStrain, kFractureWork, kSofteningExponent, kCritical};
  }

  explicit DolinskiRittelDamage(const DamageSetting& setting) : DamageModel(setting.switches) {
    const Scope& s = setting.constants;
    onset_strain_ = s.get(kOnsetStrain);
    fracture_work_ = s.get(kFractureWork);
    softening_exponent_ = s.get(kSofteningExponent);
    critical_ = s.get(kCritical);
  }

  double critical_damage() const override { return critical_; }
  double softening_factor(double d) const override {  // Eq. 22
    return 1.0 - std::pow(std::clamp(d, 0.0, 1.0), softening_exponent_);
  }
  std::string name() const override { return kName; }
  DamageVariables initial_variables() const override {
    DamageVariables v{};
    v[kOnsetWork] = kNoOnsetYet;
    return v;
  }

 protected:
  // Eq. 23 in increments: dD = dW / (W_frac - W_crit) once eps_p >= eps_crit, where W_crit
  // (Eq. 21) is the plastic work done when eps_p reached eps_crit on this point's own path.
  double evolve(double d, const DamageInput& in, MaterialState& state) const override {
    const double beyond = std::min(in.plastic_strain_increment, in.plastic_strain - onset_strain_);
    if (beyond <= 0) return d;
    double& onset_work = state.damage_variables[kOnsetWork];
    if (onset_work < 0) onset_work = in.plastic_work - in.equivalent_stress * beyond;
    const double span = fracture_work_ - onset_work;
    if (span <= 0) return 1.0;  // W_crit already beyond W_frac: the point fails at onset
    return d + in.equivalent_stress * beyond / span;
  }

 private:
  double onset_strain_, fracture_work_, softening_exponent_, critical_;
};

const Registration<DamageFactory> kRegistration(damage_registry(), kName,
                                                DolinskiRittelDamage::specs(),
                                                Construct<DolinskiRittelDamage>());

}  // namespace
}  // namespace ringfrag
