// The seam between the solvers and the constitutive models: one stress update per material point.
//
// An SPH particle and an FE quadrature point both hold a MaterialState and call Material::update
// once per time step with the kinematics of that step. Nothing constitutive lives in the solvers.
//
// Order of operations in Material::update (a strength material):
//   1. objective rotation of the deviatoric stress with the spin (Jaumann or Hughes-Winget);
//   2. elastic predictor with the damaged shear modulus G = C_D G(T) G0 (Eq. 27-28);
//   3. von Mises radial return, one-step or Newton-Raphson (Section 4.4), to the damaged yield
//      stress C_D sigma_y(eps_p, rate, T) (Eq. 25-26);
//   4. Taylor-Quinney heating (Eq. 5) and plastic work;
//   5. pressure from the EOS at the step's density and specific internal energy;
//   6. damage accumulation (Eq. 16) with the triaxiality eta = sigma_m / sigma_eq (Eq. 17);
//   7. failure at D >= D_c: deviatoric stress zero and no tension (REFERENCE.md errata 9).
// Temperature, damage and the softening factor are taken at the start of the step inside the
// return mapping (explicit in those variables); the plastic strain and its rate are implicit in
// the Newton variant.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "shared_materials/damage.hpp"
#include "shared_materials/eos.hpp"
#include "shared_materials/hardening.hpp"
#include "shared_materials/initial_damage.hpp"
#include "shared_materials/material_state.hpp"
#include "shared_materials/programmed_burn.hpp"
#include "shared_materials/return_mapping.hpp"
#include "shared_materials/strength_imperfection.hpp"
#include "shared_materials/tensor.hpp"

namespace ringfrag {

/// Kinematics of one time step at one material point (input of the seam).
struct DeformationStep {
  Tensor3 rate_of_deformation = Tensor3::Zero();  ///< D = sym(grad v) [1/s]
  Tensor3 spin = Tensor3::Zero();                 ///< W = skew(grad v) [1/s]
  double dt = 0;                                  ///< step [s]
  double density = 0;                             ///< at the end of the step [kg/m^3]
  double specific_internal_energy = 0;            ///< at the end of the step [J/kg]
  double time = 0;                                ///< at the end of the step [s] (programmed burn)
};

/// Output of the seam.
struct StressUpdate {
  Tensor3 cauchy_stress = Tensor3::Zero();  ///< [Pa], tension positive
  double pressure = 0;                      ///< [Pa], compression positive
  /// Longitudinal wave speed sqrt(c_bulk^2 + 4 G / (3 rho)) [m/s], for the CFL time step.
  double sound_speed = 0;
  double triaxiality = 0;  ///< eta = sigma_m / sigma_eq (Eq. 17); 0 where sigma_eq = 0
  /// sigma_eq after the return, before the failure rule zeroes it (with `triaxiality`, the
  /// state the damage model saw in this step) [Pa]
  double equivalent_stress = 0;
  int return_mapping_iterations = 0;
};

/// Elastic-plastic strength: elasticity, hardening, return mapping, objective rate, heating.
struct StrengthOptions {
  double shear_modulus;           ///< G0 = E0 / (2 (1 + nu)) [Pa]
  double poisson_ratio;           ///< nu [-] (also used by LEf, Eq. 20)
  double youngs_modulus;          ///< E0 [Pa]
  double specific_heat;           ///< C_p [J/(kg K)], Eq. 5
  double taylor_quinney;          ///< beta [-], Eq. 5
  bool adiabatic;                 ///< Eq. 5 heating on (false: isothermal, quasi-static tests)
  ReturnSettings return_mapping;  ///< one-step or Newton (Section 4.4)
  ObjectiveRate objective_rate;
};

class Material {
 public:
  /// A strength material (steel): `hardening` non-null; `damage` may be null (no damage).
  /// A fluid (explosive products, ideal gas): `hardening` null, deviatoric stress stays zero.
  Material(std::string name, std::unique_ptr<EquationOfState> eos,
           std::unique_ptr<HardeningLaw> hardening, std::unique_ptr<DamageModel> damage,
           StrengthOptions strength, InitialDamageField initial_damage,
           std::unique_ptr<ProgrammedBurn> burn, double initial_temperature,
           StrengthImperfection imperfection = {});

  /// The seam: advances `state` over one step and returns the stress at the end of the step.
  StressUpdate update(const DeformationStep& step, MaterialState& state) const;

  /// Initial state of the point with this global id that starts at `initial_position` [m]:
  /// the initial damage from the seeded field (Eq. 31, by id) and the local strength factor
  /// from the imperfection field (by position).
  MaterialState initial_state(std::uint64_t global_id, const Vector3& initial_position) const;

  double reference_density() const { return eos_->reference_density(); }
  double initial_specific_internal_energy() const;
  const std::string& name() const { return name_; }
  const EquationOfState& eos() const { return *eos_; }
  const HardeningLaw* hardening() const { return hardening_.get(); }
  const DamageModel* damage() const { return damage_.get(); }
  const ProgrammedBurn* burn() const { return burn_.get(); }
  const StrengthOptions& strength() const { return strength_; }
  /// One line per model and option, for logs and output headers.
  std::string describe() const;

 private:
  StressUpdate update_fluid(const DeformationStep& step, MaterialState& state) const;

  std::string name_;
  std::unique_ptr<EquationOfState> eos_;
  std::unique_ptr<HardeningLaw> hardening_;
  std::unique_ptr<DamageModel> damage_;
  StrengthOptions strength_;
  InitialDamageField initial_damage_;
  std::unique_ptr<ProgrammedBurn> burn_;
  double initial_temperature_;
  StrengthImperfection imperfection_;
};

/// Builds the material described by subsection `scope` of a case file, for example:
///   subsection steel
///     set eos = Mie-Gruneisen       # a name in eos_registry()
///     set hardening = CS fit        # none or a name in hardening_registry()
///     set damage = LEf              # none or a name in damage_registry()
///     set return mapping = Newton   # one-step | Newton
///     ...
///   end
/// The registered names, and every parameter of the chosen models with its default, are listed
/// by `ringfrag-material --list-parameters`. A solid's EOS (Mie-Gruneisen) defaults to the
/// hardening "CS fit", any other to "none"; detonation products (JWL) burn by default.
std::unique_ptr<Material> make_material(const Scope& scope);

/// Scalar constants of a strength material read by make_material (elasticity, heat, initial
/// state), for --list-parameters. Names: "heating" (adiabatic | isothermal), "return mapping"
/// (Newton | one-step), "objective rate" (Hughes-Winget | Jaumann), "triaxiality cutoff",
/// "damage threshold" (booleans) and "seed" (integer) are read too.
std::vector<ParameterSpec> strength_parameter_specs();

}  // namespace ringfrag
