// Selection of a hardening law by name; the laws are in hardening_*.cpp.
#include "shared_materials/hardening.hpp"

namespace ringfrag {

Registry<HardeningFactory>& hardening_registry() {
  static Registry<HardeningFactory> registry;
  return registry;
}

std::vector<std::string> hardening_names() { return hardening_registry().names(); }

std::vector<std::string> hardening_choices() { return hardening_registry().names({"none"}); }

std::vector<ParameterSpec> hardening_parameter_specs(const std::string& set_name) {
  return hardening_registry().at("hardening", set_name).parameters;
}

std::unique_ptr<HardeningLaw> make_hardening(const std::string& set_name,
                                             const Scope& constants_scope) {
  const auto& entry = hardening_registry().at("hardening", set_name);
  std::vector<double> values;
  for (const auto& spec : entry.parameters) values.push_back(constants_scope.get(spec));
  return entry.factory(values);
}

}  // namespace ringfrag
