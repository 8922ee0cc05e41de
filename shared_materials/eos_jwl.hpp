// The JWL equation of state of the detonation products (REFERENCE.md section 3), its named
// parameter sets and the functions of its CJ state and isentrope (used by the bore loading).
//
// Relative volume V = rho0 / rho, energy per unit initial volume E = rho0 e [J/m^3]:
//   p(V, E) = A (1 - omega/(R1 V)) exp(-R1 V) + B (1 - omega/(R2 V)) exp(-R2 V) + omega E / V.
// Detonation velocity and CJ pressure are not used by p(V, E); they fix the CJ state and through
// it the isentrope (for bore-pressure loading).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "shared_materials/eos.hpp"

namespace ringfrag {

/// Constants of one JWL set (SI units).
struct JwlParameters {
  std::string set_name;        ///< "Comp B study" or "Comp B LLNL" (overrides keep the name)
  double reference_density;    ///< rho0 [kg/m^3]
  double detonation_velocity;  ///< D [m/s]
  double cj_pressure;          ///< P_CJ [Pa]
  double A;                    ///< [Pa]
  double B;                    ///< [Pa]
  double R1;                   ///< [-]
  double R2;                   ///< [-]
  double omega;                ///< Gruneisen coefficient of the products [-]
  double E0;                   ///< detonation energy per unit initial volume [J/m^3]
};

/// Names of the JWL parameter sets: "Comp B study" (default), "Comp B LLNL".
const std::vector<std::string>& jwl_parameter_set_names();
/// Declared constants of a JWL set, with that set's defaults and sources.
std::vector<ParameterSpec> jwl_parameter_specs(const std::string& set_name);
/// Reads `jwl_scope/parameter set` (default "Comp B study") and any constant overridden in
/// `jwl_scope` (for example "explosive/JWL/A"). Unknown set names raise InputError.
JwlParameters read_jwl_parameters(const Scope& jwl_scope);

/// Full JWL pressure [Pa] at relative volume V > 0 and energy per initial volume E [J/m^3].
double jwl_pressure(const JwlParameters& p, double relative_volume, double energy_per_volume);

/// Chapman-Jouguet state from the Rayleigh line and the Hugoniot of the unreacted state:
///   V_CJ = 1 - P_CJ / (rho0 D^2),  E_CJ = E0 + P_CJ (1 - V_CJ) / 2.
struct JwlCjState {
  double relative_volume;    ///< V_CJ [-]
  double energy_per_volume;  ///< E_CJ [J/m^3]
  double pressure;           ///< p_JWL(V_CJ, E_CJ) [Pa] (equals P_CJ only for a consistent set)
};
JwlCjState jwl_cj_state(const JwlParameters& p);

/// Constant C of the isentrope through the CJ point [Pa]: p_s(V_CJ) = p_JWL(V_CJ, E_CJ).
double jwl_isentrope_constant(const JwlParameters& p);
/// Isentrope through the CJ point [Pa]: p_s(V) = A exp(-R1 V) + B exp(-R2 V) + C V^-(1+omega).
double jwl_isentrope_pressure(const JwlParameters& p, double relative_volume);
/// Energy per initial volume on that isentrope [J/m^3]:
///   E_s(V) = A/R1 exp(-R1 V) + B/R2 exp(-R2 V) + C/omega V^-omega   (so dE_s/dV = -p_s).
double jwl_isentrope_energy(const JwlParameters& p, double relative_volume);

/// The JWL equation of state (what make_eos builds for "JWL", registered in eos_jwl.cpp).
class JwlEos : public EquationOfState {
 public:
  explicit JwlEos(JwlParameters parameters);
  EosState evaluate(double density, double specific_internal_energy) const override;
  double reference_density() const override { return parameters_.reference_density; }
  /// E0 / rho0 [J/kg]: the products start from the constant-volume explosion state.
  double initial_specific_internal_energy() const override;
  std::string name() const override;
  /// V_CJ of jwl_cj_state: a JWL material burns by default, from the CJ volume on compression.
  std::optional<double> chapman_jouguet_relative_volume() const override;
  const JwlParameters& parameters() const { return parameters_; }

 private:
  JwlParameters parameters_;
};

}  // namespace ringfrag
