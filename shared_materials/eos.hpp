// Equations of state: pressure and sound speed from density and specific internal energy.
//
// Each EOS lives in its own file and registers itself in eos_registry() with its constants:
// eos_mie_gruneisen.cpp (steel, study Section 2.7), eos_jwl.cpp (detonation products,
// REFERENCE.md section 3, with named parameter sets; its functions in eos_jwl.hpp),
// eos_ideal_gas.cpp (verification scenes). Selected by name with make_eos();
// `ringfrag-material --list-parameters` lists the registered names and the chosen EOS' constants.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shared_materials/parameters.hpp"
#include "shared_materials/registry.hpp"

namespace ringfrag {

struct EosState {
  double pressure;     ///< [Pa], positive in compression
  double sound_speed;  ///< bulk (adiabatic) sound speed sqrt(dp/drho|_s) [m/s]
};

class EquationOfState {
 public:
  virtual ~EquationOfState() = default;
  /// density [kg/m^3] > 0, specific internal energy [J/kg].
  virtual EosState evaluate(double density, double specific_internal_energy) const = 0;
  /// Reference (initial) density [kg/m^3].
  virtual double reference_density() const = 0;
  /// Specific internal energy of the initial state [J/kg] (JWL: the detonation energy E0/rho0).
  virtual double initial_specific_internal_energy() const { return 0.0; }
  virtual std::string name() const = 0;
  /// A solid's EOS (Mie-Gruneisen): a material with it has strength (a hardening law) unless the
  /// case file says "hardening = none".
  virtual bool solid() const { return false; }
  /// Detonation products (JWL): the relative volume V_CJ = rho0 / rho_CJ of the Chapman-Jouguet
  /// state. A material with such an EOS burns (programmed burn) unless the case file says not.
  virtual std::optional<double> chapman_jouguet_relative_volume() const { return std::nullopt; }
};

/// Builds an EOS from its constants' subsection ("steel/Mie-Gruneisen").
using EosFactory = std::function<std::unique_ptr<EquationOfState>(const Scope& constants)>;
/// The equations of state by name.
Registry<EosFactory>& eos_registry();

/// Reads `scope/eos` (a name, default "Mie-Gruneisen") and that model's constants from
/// `scope/<name>/...`. Unknown names raise InputError listing the registered ones.
std::unique_ptr<EquationOfState> make_eos(const Scope& scope);

/// Names accepted by make_eos (the registered ones).
std::vector<std::string> eos_names();
/// Declared constants of EOS `name` with their defaults (JWL: the default set "Comp B study"),
/// for --list-parameters.
std::vector<ParameterSpec> eos_parameter_specs(const std::string& name);

}  // namespace ringfrag
