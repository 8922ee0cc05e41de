// Selection of an equation of state by name; the models are in eos_*.cpp.
#include "shared_materials/eos.hpp"

namespace ringfrag {

Registry<EosFactory>& eos_registry() {
  static Registry<EosFactory> registry;
  return registry;
}

std::vector<std::string> eos_names() { return eos_registry().names(); }

std::vector<ParameterSpec> eos_parameter_specs(const std::string& name) {
  return eos_registry().at("eos", name).parameters;
}

std::unique_ptr<EquationOfState> make_eos(const Scope& scope) {
  const std::string name = scope.get_string("eos", "Mie-Gruneisen");
  return eos_registry().at(scope.path("eos"), name).factory(scope.sub(name));
}

}  // namespace ringfrag
