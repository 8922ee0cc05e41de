// Hardening rules: the flow stress sigma_y(eps_p, rate, T) of the undamaged material.
//
// Each law lives in its own file and registers itself in hardening_registry() under the names of
// its parameter sets, with their constants: hardening_johnson_cook.cpp ("JC paper", "JC fit",
// "CS fit"), hardening_rusinek_klepaczko.cpp ("RK"), hardening_elastic.cpp ("elastic", no yield).
// `ringfrag-material --list-parameters` lists the registered names and, for the chosen law,
// every constant with its default, unit and source.
// Damage softening C_D (Eq. 25-27) is applied by the caller, not here.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shared_materials/parameters.hpp"
#include "shared_materials/registry.hpp"

namespace ringfrag {

class HardeningLaw {
 public:
  virtual ~HardeningLaw() = default;
  /// Flow stress [Pa] at equivalent plastic strain eps_p >= 0, plastic strain rate [1/s] >= 0
  /// and absolute temperature [K].
  virtual double yield_stress(double plastic_strain, double plastic_strain_rate,
                              double temperature) const = 0;
  /// E(T)/E0, the temperature factor of the elastic modulus (RK, Eq. 9); 1 for JC and CS.
  virtual double elastic_modulus_factor(double /*temperature*/) const { return 1.0; }
  virtual std::string name() const = 0;
  /// Current constants, in the order of hardening_parameter_specs(name()).
  virtual std::vector<double> constants() const = 0;
};

/// Builds a law from its constants, read from the case file in the order of the registered
/// parameter declarations.
using HardeningFactory =
    std::function<std::unique_ptr<HardeningLaw>(const std::vector<double>& constants)>;
/// The hardening laws by parameter-set name.
Registry<HardeningFactory>& hardening_registry();

/// Names accepted by make_hardening (the registered ones).
std::vector<std::string> hardening_names();
/// The values of a material's "hardening" entry: "none" (a fluid, no strength), then
/// hardening_names().
std::vector<std::string> hardening_choices();
/// Declared constants of the law behind a set name (with that set's defaults), for
/// --list-parameters and for calibration.
std::vector<ParameterSpec> hardening_parameter_specs(const std::string& set_name);

/// Builds the law named `set_name` (a registered name), reading overrides of its constants from
/// `constants_scope` (for example "steel/hardening/A").
std::unique_ptr<HardeningLaw> make_hardening(const std::string& set_name,
                                             const Scope& constants_scope);

}  // namespace ringfrag
