// The toy models of toy_models.hpp, each registered with its parameter declaration.
#include "toy_models.hpp"

#include "shared_materials/damage.hpp"
#include "shared_materials/hardening.hpp"

namespace ringfrag::test {
namespace {

constexpr ParameterSpec kFailureStrain = {"eps_f", kToyFailureStrainDefault,      1e-6, 100,
                                          "-",     "toy: constant failure strain"};
constexpr ParameterSpec kYieldStress = {"Y",  kToyYieldStressDefault,     0, 1e10,
                                        "Pa", "toy: constant flow stress"};

/// D grows linearly with the plastic strain and reaches D_c = 1 at eps_p = eps_f.
class ToyLinearDamage : public DamageModel {
 public:
  explicit ToyLinearDamage(const DamageSetting& setting)
      : DamageModel(setting.switches), failure_strain_(setting.constants.get(kFailureStrain)) {}

  double critical_damage() const override { return 1.0; }
  double softening_factor(double) const override { return 1.0; }
  std::string name() const override { return kToyDamage; }
  DamageVariables initial_variables() const override { return {0.0, failure_strain_}; }

 protected:
  double evolve(double d, const DamageInput& in, MaterialState& state) const override {
    state.damage_variables[0] += 1;                            // steps with growth
    state.damage_variables[1] -= in.plastic_strain_increment;  // strain left to failure
    return d + in.plastic_strain_increment / failure_strain_;
  }

 private:
  double failure_strain_;
};

class ToyPerfectlyPlastic : public HardeningLaw {
 public:
  explicit ToyPerfectlyPlastic(const std::vector<double>& constants) : y_(constants.at(0)) {}
  double yield_stress(double, double, double) const override { return y_; }
  std::string name() const override { return kToyHardening; }
  std::vector<double> constants() const override { return {y_}; }

 private:
  double y_;
};

const Registration<DamageFactory> kRegisterDamage(damage_registry(), kToyDamage, {kFailureStrain},
                                                  Construct<ToyLinearDamage>());
const Registration<HardeningFactory> kRegisterHardening(hardening_registry(), kToyHardening,
                                                        {kYieldStress},
                                                        Construct<ToyPerfectlyPlastic>());

}  // namespace

bool toy_models_registered() {
  return damage_registry().contains(kToyDamage) && hardening_registry().contains(kToyHardening);
}

}  // namespace ringfrag::test
