// Damage models: accumulation of D over plastic strain (Eq. 16) and the softening it causes.
//
// Each model lives in its own file and registers itself in damage_registry() with its
// constants (damage_johnson_cook.cpp "JCf", damage_lemaitre.cpp "LEf",
// damage_dolinski_rittel.cpp "DRf"); `ringfrag-material --list-parameters` lists the registered
// names and, for the chosen model, every constant with its default, unit and source.
// Switches shared by all models: the triaxiality cutoff (no accumulation for eta < -1/3, Bao &
// Wierzbicki, Section 2.4) and the threshold plastic strain (no accumulation below it,
// Section 4.5). Initial damage (Eq. 31) is added to D at t = 0; all models accumulate incrementally
// from it.
//
// Adding a model: one file deriving from DamageModel (evolve, critical_damage, softening_factor,
// name) with a Registration object, and its test. History beyond D goes in the model's
// MaterialState::damage_variables, whose initial values it declares in initial_variables().
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shared_materials/material_state.hpp"
#include "shared_materials/parameters.hpp"
#include "shared_materials/registry.hpp"

namespace ringfrag {

/// What a damage model sees of one step (stresses are the actual, damaged Cauchy values).
struct DamageInput {
  double plastic_strain_increment = 0;  ///< d eps_p of the step [-]
  double plastic_strain = 0;            ///< eps_p at the end of the step [-]
  double plastic_strain_rate = 0;       ///< [1/s]
  double equivalent_stress = 0;         ///< sigma_eq after the return [Pa]
  double triaxiality = 0;               ///< eta = sigma_m / sigma_eq (Eq. 17)
  double temperature = 0;               ///< [K]
  double plastic_work = 0;              ///< W at the end of the step [J/m^3] (Eq. 24)
};

struct DamageSwitches {
  bool triaxiality_cutoff = true;          ///< no accumulation for eta < cutoff (study default: on)
  double cutoff_triaxiality = -1.0 / 3.0;  ///< Bao & Wierzbicki 2005
  bool threshold = false;                  ///< no accumulation while eps_p < threshold_strain
  double threshold_strain = 0.1;           ///< study Section 4.5 (LEf)
};

class DamageModel {
 public:
  explicit DamageModel(DamageSwitches switches) : switches_(switches) {}
  virtual ~DamageModel() = default;

  /// Advances state.damage over one step (the switches gate the accumulation). Sets
  /// state.failed when D reaches D_c.
  void accumulate(const DamageInput& in, MaterialState& state) const;

  /// D_c (Eq. 15).
  virtual double critical_damage() const = 0;
  /// Factor on the yield stress and the elastic modulus (Eq. 25-28; DRf: Eq. 22).
  virtual double softening_factor(double damage) const = 0;
  virtual std::string name() const = 0;
  /// Initial values of the model's MaterialState::damage_variables (Material::initial_state
  /// sets them); zero unless the model says otherwise.
  virtual DamageVariables initial_variables() const { return {}; }
  const DamageSwitches& switches() const { return switches_; }

 protected:
  /// Damage at the end of the step, from the damage at its start (no gating). May update the
  /// model's state.damage_variables.
  virtual double evolve(double damage, const DamageInput& in, MaterialState& state) const = 0;

 private:
  DamageSwitches switches_;
};

/// C_D = 1 - (D/D_c)^(1/c), Eq. 25; c = 0 means no coupling (C_D = 1 below D_c).
double coupling_factor(double damage, double critical_damage, double c);
/// The exponent c of Eq. 25, a constant of each model that softens with coupling_factor.
inline constexpr ParameterSpec kCouplingExponent = {
    "c", 0.3, 0, 100, "-", "softening exponent of Eq. 25; 0 = no coupling (study 4.3)"};
/// Source of the constants chosen so that a model fails where JCf does in quasi-static tension.
inline constexpr const char* kCalibratedToJcf =
    "calibrated: fails at the JCf strain in quasi-static tension, docs/damage_calibration.md";

/// What a damage model's factory is given: its constants' subsection ("steel/damage"), the
/// switches and the elasticity (E0, nu).
struct DamageSetting {
  const Scope& constants;
  DamageSwitches switches;
  double youngs_modulus;
  double poisson_ratio;
};
using DamageFactory = std::function<std::unique_ptr<DamageModel>(const DamageSetting&)>;
/// The damage models by name ("none" is not registered: it means no model).
Registry<DamageFactory>& damage_registry();

/// "none" followed by the registered names.
std::vector<std::string> damage_names();
/// Declared constants of model `name` (none for "none").
std::vector<ParameterSpec> damage_parameter_specs(const std::string& name);

/// Builds damage model `name` with constants from `constants_scope` ("steel/damage/...") and the
/// switches from `material_scope`. Returns null for "none". E0 and nu come from the elasticity.
std::unique_ptr<DamageModel> make_damage(const std::string& name, const Scope& constants_scope,
                                         const Scope& material_scope, double youngs_modulus,
                                         double poisson_ratio);

}  // namespace ringfrag
