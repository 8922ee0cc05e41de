// "JWL": the detonation products' EOS (REFERENCE.md section 3) and its parameter sets.
//
// Equation numbers (E6)-(E9) refer to the comments in this file and eos_jwl.hpp ((E1)-(E5) are
// those of the Mie-Gruneisen and ideal-gas files); sources are given where the constants are
// declared.
#include "shared_materials/eos_jwl.hpp"

#include <algorithm>
#include <cmath>

namespace ringfrag {
namespace {

constexpr const char* kName = "JWL";

// ---- JWL parameter sets -------------------------------------------------------------------------

constexpr const char* kLlnl = "Dobratz & Crawford 1985 (LLNL Explosives Handbook), Composition B";
constexpr const char* kLlnlForStudy =
    "Dobratz & Crawford 1985, Composition B (the study gives no JWL coefficients)";
constexpr const char* kStudy = "study Section 2.7 (REFERENCE.md section 3)";

/// The constants of one set in the order of JwlParameters; min/max shared by both sets.
std::vector<ParameterSpec> jwl_specs(double rho0, double d, double p_cj, const char* cj_source,
                                     const char* coefficient_source) {
  return {
      {"reference density", rho0, 1.0, 1.0e5, "kg/m^3", cj_source},
      {"detonation velocity", d, 1.0, 1.0e5, "m/s", cj_source},
      {"CJ pressure", p_cj, 1.0, 1.0e13, "Pa", cj_source},
      {"A", 524.2e9, 0.0, 1.0e13, "Pa", coefficient_source},
      {"B", 7.678e9, -1.0e13, 1.0e13, "Pa", coefficient_source},
      {"R1", 4.2, 0.01, 100.0, "-", coefficient_source},
      {"R2", 1.1, 0.01, 100.0, "-", coefficient_source},
      {"omega", 0.34, 0.01, 10.0, "-", coefficient_source},
      {"E0", 8.5e9, 0.0, 1.0e12, "J/m^3", coefficient_source},
  };
}

// "Comp B study": the study's rho0, D and P_CJ ("292 Mbar" read as 0.292 Mbar = 29.2 GPa) with
// the LLNL coefficients. Not a fitted set: p_JWL(V_CJ, E_CJ) = 27.2 GPa against P_CJ = 29.2 GPa,
// so its CJ point is only ~7 % consistent (the isentrope goes through p_JWL(V_CJ, E_CJ)).
std::vector<ParameterSpec> comp_b_study_specs() {
  return jwl_specs(1740.0, 8250.0, 29.2e9, kStudy, kLlnlForStudy);
}
std::vector<ParameterSpec> comp_b_llnl_specs() {
  return jwl_specs(1717.0, 7980.0, 29.5e9, kLlnl, kLlnl);
}

/// The named parameter sets; the first is the default.
struct JwlSet {
  const char* name;
  std::vector<ParameterSpec> (*specs)();
};
constexpr JwlSet kSets[] = {{"Comp B study", comp_b_study_specs},
                            {"Comp B LLNL", comp_b_llnl_specs}};

// ---- JWL equation of state ----------------------------------------------------------------------

/// Energy-independent part of the JWL pressure (E6) and its slope dg/dV:
///   g(V) = A (1 - omega/(R1 V)) exp(-R1 V) + B (1 - omega/(R2 V)) exp(-R2 V),
///   dg/dV = sum_i A_i [omega/(R_i V^2) + omega/V - R_i] exp(-R_i V).
struct JwlCold {
  double g, dg_dv;
};

JwlCold jwl_cold(const JwlParameters& p, double v) {
  const double ea = std::exp(-p.R1 * v);
  const double eb = std::exp(-p.R2 * v);
  const double w = p.omega;
  return {p.A * (1.0 - w / (p.R1 * v)) * ea + p.B * (1.0 - w / (p.R2 * v)) * eb,
          p.A * (w / (p.R1 * v * v) + w / v - p.R1) * ea +
              p.B * (w / (p.R2 * v * v) + w / v - p.R2) * eb};
}

std::unique_ptr<EquationOfState> make_jwl(const Scope& s) {
  return std::make_unique<JwlEos>(read_jwl_parameters(s));
}

/// Registered with the constants of the default set (another set: "JWL/parameter set").
const Registration<EosFactory> kRegistration(eos_registry(), kName, kSets[0].specs(), make_jwl);

}  // namespace

// ---- public JWL functions -----------------------------------------------------------------------

const std::vector<std::string>& jwl_parameter_set_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const JwlSet& set : kSets) n.push_back(set.name);
    return n;
  }();
  return names;
}

std::vector<ParameterSpec> jwl_parameter_specs(const std::string& set_name) {
  return kSets[select_by_name("JWL/parameter set", set_name, jwl_parameter_set_names())].specs();
}

JwlParameters read_jwl_parameters(const Scope& jwl_scope) {
  const std::string set_name = jwl_scope.get_string("parameter set", kSets[0].name);
  select_by_name(jwl_scope.path("parameter set"), set_name, jwl_parameter_set_names());
  const std::vector<ParameterSpec> specs = jwl_parameter_specs(set_name);
  double v[9];
  for (std::size_t i = 0; i < specs.size(); ++i) v[i] = jwl_scope.get(specs[i]);
  return {set_name, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]};
}

// (E6) p(V, E) = g(V) + omega E / V.
double jwl_pressure(const JwlParameters& p, double relative_volume, double energy_per_volume) {
  return jwl_cold(p, relative_volume).g + p.omega * energy_per_volume / relative_volume;
}

// (E7) Rayleigh line and Hugoniot from the unreacted state (V = 1, p = 0, E = E0):
//   V_CJ = 1 - P_CJ / (rho0 D^2),  E_CJ = E0 + P_CJ (1 - V_CJ) / 2.
JwlCjState jwl_cj_state(const JwlParameters& p) {
  const double v_cj =
      1.0 - p.cj_pressure / (p.reference_density * p.detonation_velocity * p.detonation_velocity);
  const double e_cj = p.E0 + 0.5 * p.cj_pressure * (1.0 - v_cj);
  return {v_cj, e_cj, jwl_pressure(p, v_cj, e_cj)};
}

// (E8) C = [p_JWL(V_CJ, E_CJ) - A exp(-R1 V_CJ) - B exp(-R2 V_CJ)] V_CJ^(1 + omega).
double jwl_isentrope_constant(const JwlParameters& p) {
  const JwlCjState cj = jwl_cj_state(p);
  const double v = cj.relative_volume;
  const double exponential_terms = p.A * std::exp(-p.R1 * v) + p.B * std::exp(-p.R2 * v);
  return (cj.pressure - exponential_terms) * std::pow(v, 1.0 + p.omega);
}

// (E9) p_s(V) = A exp(-R1 V) + B exp(-R2 V) + C V^-(1+omega).
double jwl_isentrope_pressure(const JwlParameters& p, double relative_volume) {
  const double v = relative_volume;
  return p.A * std::exp(-p.R1 * v) + p.B * std::exp(-p.R2 * v) +
         jwl_isentrope_constant(p) * std::pow(v, -(1.0 + p.omega));
}

// E_s(V) = A/R1 exp(-R1 V) + B/R2 exp(-R2 V) + C/omega V^-omega, the antiderivative of -p_s.
double jwl_isentrope_energy(const JwlParameters& p, double relative_volume) {
  const double v = relative_volume;
  return p.A / p.R1 * std::exp(-p.R1 * v) + p.B / p.R2 * std::exp(-p.R2 * v) +
         jwl_isentrope_constant(p) / p.omega * std::pow(v, -p.omega);
}

JwlEos::JwlEos(JwlParameters parameters) : parameters_(std::move(parameters)) {}

std::string JwlEos::name() const { return kName; }

std::optional<double> JwlEos::chapman_jouguet_relative_volume() const {
  return jwl_cj_state(parameters_).relative_volume;
}

double JwlEos::initial_specific_internal_energy() const {
  return parameters_.E0 / parameters_.reference_density;
}

// (E6) with V = rho0/rho and omega E / V = omega rho e; sound speed from (E3) with
// dp/de|_rho = omega rho and dp/drho|_e = dg/dV dV/drho + omega e, dV/drho = -V/rho.
// c^2 is floored at 0 (states far off the products' isentrope, e.g. e < 0).
EosState JwlEos::evaluate(double density, double specific_internal_energy) const {
  const JwlParameters& p = parameters_;
  const double v = p.reference_density / density;
  const JwlCold cold = jwl_cold(p, v);
  const double pressure = cold.g + p.omega * density * specific_internal_energy;
  const double dp_drho = -cold.dg_dv * v / density + p.omega * specific_internal_energy;
  const double c2 = dp_drho + p.omega * pressure / density;  // (p/rho^2) * omega rho
  return {pressure, std::sqrt(std::max(c2, 0.0))};
}

}  // namespace ringfrag
