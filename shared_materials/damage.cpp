// The part of the damage code every model shares: the switches, the coupling factor of Eq. 25 and
// selection by name. The models are in damage_*.cpp.
#include "shared_materials/damage.hpp"

#include <algorithm>
#include <cmath>

namespace ringfrag {

void DamageModel::accumulate(const DamageInput& input, MaterialState& state) const {
  if (state.failed || input.plastic_strain_increment <= 0) return;
  if (switches_.triaxiality_cutoff && input.triaxiality < switches_.cutoff_triaxiality) return;
  DamageInput in = input;
  if (switches_.threshold) {  // only the part of the increment beyond the threshold counts
    const double beyond = in.plastic_strain - switches_.threshold_strain;
    if (beyond <= 0) return;
    in.plastic_strain_increment = std::min(in.plastic_strain_increment, beyond);
  }
  state.damage = std::max(state.damage, evolve(state.damage, in, state));
  if (state.damage >= critical_damage()) {
    state.damage = critical_damage();
    state.failed = true;
  }
}

double coupling_factor(double damage, double critical_damage, double c) {
  const double ratio = std::clamp(damage / critical_damage, 0.0, 1.0);
  if (c <= 0) return ratio < 1.0 ? 1.0 : 0.0;  // (D/D_c)^(1/0) = 0 below D_c
  return 1.0 - std::pow(ratio, 1.0 / c);       // Eq. 25
}

namespace {
constexpr const char* kNoDamage = "none";
}  // namespace

Registry<DamageFactory>& damage_registry() {
  static Registry<DamageFactory> registry;
  return registry;
}

std::vector<std::string> damage_names() { return damage_registry().names({kNoDamage}); }

std::vector<ParameterSpec> damage_parameter_specs(const std::string& name) {
  if (name == kNoDamage) return {};
  return damage_registry().at("damage", name, {kNoDamage}).parameters;
}

std::unique_ptr<DamageModel> make_damage(const std::string& name, const Scope& constants_scope,
                                         const Scope& material_scope, double youngs_modulus,
                                         double poisson_ratio) {
  if (name == kNoDamage) return nullptr;
  const auto& entry = damage_registry().at(material_scope.path("damage"), name, {kNoDamage});
  DamageSwitches sw;
  sw.triaxiality_cutoff = material_scope.get_bool("triaxiality cutoff", true);
  sw.threshold = material_scope.get_bool("damage threshold", false);
  sw.threshold_strain = material_scope.get(
      {"threshold strain", 0.1, 0, 100, "-", "threshold plastic strain, study Section 4.5"});
  return entry.factory({constants_scope, sw, youngs_modulus, poisson_ratio});
}

}  // namespace ringfrag
