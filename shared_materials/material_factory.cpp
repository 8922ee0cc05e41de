// make_material: builds a Material from the entries of one case-file subsection.
#include <cmath>
#include <optional>

#include "shared_materials/material.hpp"

namespace ringfrag {
namespace {

constexpr const char* kTable2 = "study Table 2";

// Elasticity, heat and initial state of a strength material.
const ParameterSpec kYoungsModulus = {"youngs modulus", 212e9, 1e3, 1e13, "Pa", kTable2};
const ParameterSpec kPoissonRatio = {
    "poisson ratio", 0.29, 0.0, 0.4999, "-", "literature value for 4340, REFERENCE.md section 2"};
const ParameterSpec kSpecificHeat = {"specific heat", 470, 1, 1e5, "J/(kg K)", kTable2};
const ParameterSpec kTaylorQuinney = {
    "taylor quinney", 0.9, 0, 1, "-", "beta of Eq. 5, study Section 2.2.1"};
const ParameterSpec kInitialTemperature = {
    "initial temperature", 293, 1, 5000, "K", "room temperature, REFERENCE.md section 2"};
const ParameterSpec kNewtonTolerance = {
    "newton tolerance", 1e-5, 1e-14, 0.1, "-", "relative cutoff of Section 4.4"};
const ParameterSpec kInitialDamage = {
    "initial damage max", 0.0, 0, 1, "-", "D0_max of Eq. 31 (study baseline 0.1)"};

// The imperfection field (shared_materials/strength_imperfection.hpp). No published value for
// this steel: the defaults leave the material uniform, as the study's.
const ParameterSpec kStrengthVariation = {
    "strength variation",
    0.0,
    0,
    0.3,
    "-",
    "relative standard deviation of the local yield stress (0: uniform material)"};
const ParameterSpec kStrengthCorrelationLength = {
    "strength correlation length",
    2e-3,
    1e-6,
    1,
    "m",
    "correlation length of the yield-stress field (Gaussian covariance)"};

StrengthOptions read_strength(const Scope& scope) {
  StrengthOptions o;
  o.youngs_modulus = scope.get(kYoungsModulus);
  o.poisson_ratio = scope.get(kPoissonRatio);
  o.shear_modulus = o.youngs_modulus / (2.0 * (1.0 + o.poisson_ratio));
  o.specific_heat = scope.get(kSpecificHeat);
  o.taylor_quinney = scope.get(kTaylorQuinney);
  const std::string heating = scope.get_string("heating", "adiabatic");
  o.adiabatic = select_by_name(scope.path("heating"), heating, {"adiabatic", "isothermal"}) == 0;
  const std::string method = scope.get_string("return mapping", "Newton");
  o.return_mapping.method =
      select_by_name(scope.path("return mapping"), method, {"Newton", "one-step"}) == 0
          ? ReturnMappingMethod::newton
          : ReturnMappingMethod::one_step;
  o.return_mapping.tolerance = scope.get(kNewtonTolerance);
  const std::string rate = scope.get_string("objective rate", "Hughes-Winget");
  o.objective_rate =
      select_by_name(scope.path("objective rate"), rate, {"Hughes-Winget", "Jaumann"}) == 0
          ? ObjectiveRate::hughes_winget
          : ObjectiveRate::jaumann;
  return o;
}

}  // namespace

std::vector<ParameterSpec> strength_parameter_specs() {
  return {kYoungsModulus, kPoissonRatio,       kSpecificHeat,
          kTaylorQuinney, kInitialTemperature, kNewtonTolerance,
          kInitialDamage, kStrengthVariation,  kStrengthCorrelationLength};
}

std::unique_ptr<Material> make_material(const Scope& scope) {
  std::unique_ptr<EquationOfState> eos = make_eos(scope);
  const std::string hardening_name =
      scope.get_string("hardening", eos->solid() ? "CS fit" : "none");
  select_by_name(scope.path("hardening"), hardening_name,
                 hardening_choices());  // lists the choices if it is not there

  std::unique_ptr<HardeningLaw> hardening;
  std::unique_ptr<DamageModel> damage;
  StrengthOptions strength{};
  InitialDamageField initial_damage;
  StrengthImperfection imperfection;
  if (hardening_name != "none") {
    hardening = make_hardening(hardening_name, scope.sub("hardening"));
    strength = read_strength(scope);
    damage = make_damage(scope.get_string("damage", "none"), scope.sub("damage"), scope,
                         strength.youngs_modulus, strength.poisson_ratio);
    initial_damage.max_damage = scope.get(kInitialDamage);
    initial_damage.seed =
        static_cast<std::uint64_t>(scope.get_integer("seed", 1, 0, kMaxExactInteger));
    imperfection = StrengthImperfection(scope.get(kStrengthVariation),
                                        scope.get(kStrengthCorrelationLength), initial_damage.seed);
  }
  std::unique_ptr<ProgrammedBurn> burn;
  const std::optional<double> cj_relative_volume = eos->chapman_jouguet_relative_volume();
  if (scope.get_bool("programmed burn", cj_relative_volume.has_value())) {
    burn = std::make_unique<ProgrammedBurn>(ProgrammedBurn::from_parameters(scope));
    if (cj_relative_volume && scope.get_bool("programmed burn/compression burn", true)) {
      burn->set_cj_relative_volume(*cj_relative_volume);
    }
  }
  const double temperature = scope.get(kInitialTemperature);
  const std::string name = scope.prefix().empty() ? "material" : scope.prefix();
  return std::make_unique<Material>(name, std::move(eos), std::move(hardening), std::move(damage),
                                    strength, initial_damage, std::move(burn), temperature,
                                    std::move(imperfection));
}

}  // namespace ringfrag
