// Equations of state against independent values: the Hugoniot, REFERENCE.md section 4, the JWL
// CJ point and isentrope (integrated here from de = -p dv), sound speeds against finite
// differences.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "shared_materials/eos_jwl.hpp"
#include "shared_materials/parameters.hpp"
#include "test_support.hpp"

namespace ringfrag {
namespace {

// Study Section 2.7 (steel) and Dobratz & Crawford 1985 (Comp B), written out independently.
constexpr double kC0 = 4570.0, kS1 = 1.4, kGamma0 = 1.67, kRhoSteel = 7800.0;
constexpr double kLlnlRho0 = 1717.0, kLlnlD = 7980.0, kLlnlPcj = 29.5e9;
constexpr double kStudyRho0 = 1740.0, kStudyD = 8250.0, kStudyPcj = 29.2e9;

std::unique_ptr<EquationOfState> eos_from(Parameters& parameters, const std::string& material) {
  return make_eos(Scope(parameters, material));
}

std::unique_ptr<EquationOfState> steel_eos() {
  Parameters p;
  p.set("steel/eos", "Mie-Gruneisen");
  return eos_from(p, "steel");
}

std::unique_ptr<EquationOfState> jwl_eos(const std::string& set) {
  Parameters p;
  p.set("explosive/eos", "JWL");
  p.set("explosive/JWL/parameter set", set);
  return eos_from(p, "explosive");
}

const JwlEos& as_jwl(const EquationOfState& eos) { return dynamic_cast<const JwlEos&>(eos); }

using test::error_message;

/// c^2 = dp/drho|_s by a central difference along the isentrope de = (p / rho^2) drho (second
/// order: the curvature of e(rho) enters both sides with the same sign and cancels).
double isentrope_sound_speed(const EquationOfState& eos, double rho, double e) {
  const double h = 1e-5 * rho;
  const double slope = eos.evaluate(rho, e).pressure / (rho * rho);
  const double p_plus = eos.evaluate(rho + h, e + slope * h).pressure;
  const double p_minus = eos.evaluate(rho - h, e - slope * h).pressure;
  return std::sqrt((p_plus - p_minus) / (2 * h));
}

// ---- Mie-Gruneisen ------------------------------------------------------------------------------

TEST(MieGruneisenEos, PressureOnTheHugoniotEqualsRho0UsUp) {
  const auto eos = steel_eos();
  for (double up : {200.0, 500.0, 1000.0}) {
    const double us = kC0 + kS1 * up;               // linear U_s-u_p fit
    const double rho = kRhoSteel * us / (us - up);  // mass conservation
    const double e_h = 0.5 * up * up;               // Hugoniot energy from rest: u_p^2 / 2
    const double p_h = kRhoSteel * us * up;         // momentum conservation
    EXPECT_NEAR(eos->evaluate(rho, e_h).pressure, p_h, 1e-9 * p_h) << "u_p = " << up;
  }
}

TEST(MieGruneisenEos, SymmetricImpactPressuresOfReferenceSection4) {
  // REFERENCE.md section 4: u_p = v/2; 3.67, 9.59, 20.6 GPa at v = 200, 500, 1000 m/s.
  const auto eos = steel_eos();
  const double v[] = {200.0, 500.0, 1000.0};
  const double expected_gpa[] = {3.67, 9.59, 20.6};
  const double half_last_digit[] = {0.005, 0.005, 0.05};
  for (int i = 0; i < 3; ++i) {
    const double up = 0.5 * v[i];
    const double us = kC0 + kS1 * up;
    const double rho = kRhoSteel * us / (us - up);
    const double p_gpa = eos->evaluate(rho, 0.5 * up * up).pressure / 1e9;
    EXPECT_NEAR(p_gpa, expected_gpa[i], half_last_digit[i]) << "v = " << v[i];
  }
}

TEST(MieGruneisenEos, TensionBranchIsLinear) {
  // mu = -0.01, e = 0: p = rho0 c0^2 mu.
  const auto eos = steel_eos();
  const double expected = -0.01 * kRhoSteel * kC0 * kC0;
  EXPECT_NEAR(eos->evaluate(kRhoSteel * (1 - 0.01), 0.0).pressure, expected,
              1e-12 * std::abs(expected));
}

TEST(MieGruneisenEos, SoundSpeedAtReferenceStateIsC0) {
  const auto eos = steel_eos();
  const EosState s = eos->evaluate(kRhoSteel, 0.0);
  EXPECT_NEAR(s.pressure, 0.0, 1e-6);
  EXPECT_NEAR(s.sound_speed, kC0, 1e-9 * kC0);
}

TEST(MieGruneisenEos, SoundSpeedMatchesFiniteDifferenceAlongIsentrope) {
  const auto eos = steel_eos();
  const double states[][2] = {{1.10 * kRhoSteel, 1e5},
                              {1.30 * kRhoSteel, 5e5},
                              {0.98 * kRhoSteel, 0.0},
                              {0.995 * kRhoSteel, 2e5}};
  for (const auto& s : states) {
    const double c_fd = isentrope_sound_speed(*eos, s[0], s[1]);
    EXPECT_NEAR(eos->evaluate(s[0], s[1]).sound_speed, c_fd, 1e-6 * c_fd) << "rho = " << s[0];
  }
}

TEST(MieGruneisenEos, SoundSpeedFloorInDeepTension) {
  // rho = rho0/2, e = 0: c^2 = c0^2 + (-rho0 c0^2 / 2) gamma0 rho0 / (rho0/2)^2
  //                        = c0^2 (1 - 2 gamma0) < 0, so the documented floor 0.1 c0 applies.
  const auto eos = steel_eos();
  EXPECT_DOUBLE_EQ(eos->evaluate(0.5 * kRhoSteel, 0.0).sound_speed, 0.1 * kC0);
}

TEST(MieGruneisenEos, CompressionClampedBeforeThePole) {
  // 1 - (S1 - 1) mu = 0.05 at mu = 0.95 / 0.4 = 2.375; denser states give the same pressure:
  // p = rho0 c0^2 * 2.375 (1 + 0.165 * 2.375) / 0.05^2 = 1322.3 rho0 c0^2 (e = 0).
  const auto eos = steel_eos();
  const double k = kRhoSteel * kC0 * kC0;
  const double at_clamp = k * 2.375 * (1 + (1 - kGamma0 / 2) * 2.375) / (0.05 * 0.05);
  EXPECT_NEAR(at_clamp / k, 1322.3, 0.1);
  EXPECT_NEAR(eos->evaluate(kRhoSteel * 3.375, 0.0).pressure, at_clamp, 1e-9 * at_clamp);
  EXPECT_NEAR(eos->evaluate(kRhoSteel * 5.0, 0.0).pressure, at_clamp, 1e-9 * at_clamp);
  EXPECT_TRUE(std::isfinite(eos->evaluate(kRhoSteel * 5.0, 0.0).sound_speed));
}

// ---- JWL ----------------------------------------------------------------------------------------

TEST(JwlEos, LlnlPressureAtCjPointIsPcj) {
  const auto eos = jwl_eos("Comp B LLNL");
  // V_CJ = 1 - 29.5e9 / (1717 * 7980^2) = 0.7302, E_CJ = 8.5e9 + 29.5e9 * 0.2698 / 2 = 12.48e9.
  const double v_cj = 1 - kLlnlPcj / (kLlnlRho0 * kLlnlD * kLlnlD);
  const double e_cj = 8.5e9 + 0.5 * kLlnlPcj * (1 - v_cj);
  EXPECT_NEAR(v_cj, 0.7302, 1e-4);
  // Hand check: 524.2 (1 - 0.34/(4.2*0.7302)) e^-3.0668 = 21.70 GPa,
  //             7.678 (1 - 0.34/(1.1*0.7302)) e^-0.8032 = 1.98 GPa,
  //             0.34 * 12.48 / 0.7302 = 5.81 GPa; sum 29.5 GPa.
  const double p = eos->evaluate(kLlnlRho0 / v_cj, e_cj / kLlnlRho0).pressure;
  EXPECT_NEAR(p, kLlnlPcj, 0.01 * kLlnlPcj);
  EXPECT_NEAR(p / 1e9, 21.70 + 1.98 + 5.81, 0.02);

  const JwlCjState cj = jwl_cj_state(as_jwl(*eos).parameters());
  EXPECT_NEAR(cj.relative_volume, v_cj, 1e-12);
  EXPECT_NEAR(cj.energy_per_volume, e_cj, 1e-12 * e_cj);
  EXPECT_NEAR(cj.pressure, p, 1e-9 * p);
}

TEST(JwlEos, StudySetCjPointIsOnlyApproximatelyConsistent) {
  // V_CJ = 1 - 29.2e9 / (1740 * 8250^2) = 0.75344, E_CJ = 8.5e9 + 29.2e9 * 0.24656 / 2 = 12.10e9.
  // Hand: 19.76 + 1.977 + 0.34 * 12.10 / 0.75344 (= 5.460) = 27.2 GPa, ~7 % below 29.2 GPa.
  const auto eos = jwl_eos("Comp B study");
  const double v_cj = 1 - kStudyPcj / (kStudyRho0 * kStudyD * kStudyD);
  const double e_cj = 8.5e9 + 0.5 * kStudyPcj * (1 - v_cj);
  const double p = eos->evaluate(kStudyRho0 / v_cj, e_cj / kStudyRho0).pressure;
  EXPECT_NEAR(p / 1e9, 27.2, 0.1);
  const double mismatch = (kStudyPcj - p) / kStudyPcj;
  EXPECT_GT(mismatch, 0.06);
  EXPECT_LT(mismatch, 0.08);
  // The isentrope goes through the JWL pressure at the CJ point, not through P_CJ.
  EXPECT_NEAR(jwl_isentrope_pressure(as_jwl(*eos).parameters(), v_cj), p, 1e-12 * p);
}

TEST(JwlEos, DefaultSetIsTheStudySet) {
  Parameters p;
  p.set("explosive/eos", "JWL");
  const auto eos = eos_from(p, "explosive");
  EXPECT_EQ(eos->name(), "JWL");
  EXPECT_EQ(as_jwl(*eos).parameters().set_name, "Comp B study");
  EXPECT_EQ(eos->reference_density(), kStudyRho0);
  EXPECT_DOUBLE_EQ(eos->initial_specific_internal_energy(), 8.5e9 / kStudyRho0);  // E0 / rho0
}

TEST(JwlEos, ConstantsCanBeOverridden) {
  Parameters p;
  p.set("explosive/eos", "JWL");
  p.set("explosive/JWL/parameter set", "Comp B LLNL");
  p.set("explosive/JWL/A", "600e9");
  p.set("explosive/JWL/omega", "0.3");
  const JwlParameters& j = as_jwl(*eos_from(p, "explosive")).parameters();
  EXPECT_EQ(j.A, 600e9);
  EXPECT_EQ(j.omega, 0.3);
  EXPECT_EQ(j.B, 7.678e9);  // untouched LLNL value
  EXPECT_TRUE(p.unread_entries().empty());
}

TEST(JwlEos, UnknownParameterSetIsRejected) {
  const std::string message = error_message([] { jwl_eos("PETN"); });
  EXPECT_NE(message.find("PETN"), std::string::npos) << message;
  EXPECT_NE(message.find("Comp B LLNL"), std::string::npos) << message;
}

TEST(JwlEos, IsentropeMatchesIntegrationOfTheFullEos) {
  // dE/dV = -p(V, E) (de = -p dv with V = rho0 v, E = rho0 e), RK4 from the CJ state.
  const auto eos = jwl_eos("Comp B LLNL");
  const JwlParameters& j = as_jwl(*eos).parameters();
  auto rhs = [&](double v, double e_vol) {
    return -eos->evaluate(kLlnlRho0 / v, e_vol / kLlnlRho0).pressure;
  };
  double v = 1 - kLlnlPcj / (kLlnlRho0 * kLlnlD * kLlnlD);
  double e_vol = 8.5e9 + 0.5 * kLlnlPcj * (1 - v);
  for (double target : {1.0, 2.0, 4.0, 7.0}) {
    const int steps = 4000;
    const double h = (target - v) / steps;
    for (int i = 0; i < steps; ++i, v += h) {
      const double k1 = rhs(v, e_vol);
      const double k2 = rhs(v + h / 2, e_vol + h / 2 * k1);
      const double k3 = rhs(v + h / 2, e_vol + h / 2 * k2);
      const double k4 = rhs(v + h, e_vol + h * k3);
      e_vol += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    v = target;
    const double p_integrated = -rhs(v, e_vol);
    const double p_s = jwl_isentrope_pressure(j, v);
    EXPECT_NEAR(p_s, p_integrated, 1e-4 * p_integrated) << "V = " << v;
    const double e_s = jwl_isentrope_energy(j, v);
    EXPECT_NEAR(e_s, e_vol, 1e-6 * e_vol) << "V = " << v;
  }
}

TEST(JwlEos, IsentropeEnergyDerivativeIsMinusPressure) {
  const auto eos = jwl_eos("Comp B LLNL");
  const JwlParameters& j = as_jwl(*eos).parameters();
  for (double v : {0.8, 1.0, 2.0, 4.0, 7.0}) {
    const double h = 1e-5 * v;
    const double dedv = (jwl_isentrope_energy(j, v + h) - jwl_isentrope_energy(j, v - h)) / (2 * h);
    const double p_s = jwl_isentrope_pressure(j, v);
    EXPECT_NEAR(-dedv, p_s, 1e-7 * p_s) << "V = " << v;
    // And the full EOS at the isentrope's energy gives the isentrope's pressure.
    const double p = eos->evaluate(kLlnlRho0 / v, jwl_isentrope_energy(j, v) / kLlnlRho0).pressure;
    EXPECT_NEAR(p, p_s, 1e-10 * p_s) << "V = " << v;
  }
}

TEST(JwlEos, SoundSpeedMatchesFiniteDifferenceAlongIsentrope) {
  const auto eos = jwl_eos("Comp B LLNL");
  const double e0 = 8.5e9 / kLlnlRho0;
  const double states[][2] = {{kLlnlRho0 / 0.7302, 12.48e9 / kLlnlRho0},  // CJ state
                              {kLlnlRho0, e0},                            // explosion state
                              {kLlnlRho0 / 2.0, 0.5 * e0},
                              {kLlnlRho0 / 7.0, 0.1 * e0}};
  for (const auto& s : states) {
    const double c_fd = isentrope_sound_speed(*eos, s[0], s[1]);
    EXPECT_NEAR(eos->evaluate(s[0], s[1]).sound_speed, c_fd, 1e-6 * c_fd) << "rho = " << s[0];
  }
}

// ---- ideal gas ----------------------------------------------------------------------------------

TEST(IdealGasEos, PressureAndSoundSpeedFormulas) {
  Parameters p;
  p.set("gas/eos", "ideal gas");
  p.set("gas/ideal gas/gamma", "1.4");
  const auto eos = eos_from(p, "gas");
  EXPECT_EQ(eos->reference_density(), 1.0);  // documented default
  // Air-like: rho = 1.2, p = 1e5 -> e = p / ((gamma - 1) rho) = 208333.3 J/kg, c = 341.57 m/s.
  const double e = 1e5 / (0.4 * 1.2);
  const EosState s = eos->evaluate(1.2, e);
  EXPECT_NEAR(s.pressure, 1e5, 1e-9);
  EXPECT_NEAR(s.sound_speed, std::sqrt(1.4e5 / 1.2), 1e-9);
  EXPECT_NEAR(s.sound_speed, 341.565, 1e-3);
  // Sod left state: rho = 1, p = 1, gamma = 1.4 -> e = 2.5, c = sqrt(1.4).
  EXPECT_NEAR(eos->evaluate(1.0, 2.5).pressure, 1.0, 1e-14);
  EXPECT_NEAR(eos->evaluate(1.0, 2.5).sound_speed, std::sqrt(1.4), 1e-14);
  EXPECT_NEAR(eos->evaluate(1.2, e).sound_speed, isentrope_sound_speed(*eos, 1.2, e), 1e-6 * 341.6);
}

TEST(IdealGasEos, GammaIsReadFromTheCaseFile) {
  Parameters p;
  p.set("gas/eos", "ideal gas");
  p.set("gas/ideal gas/gamma", "1.6667");
  p.set("gas/ideal gas/reference density", "1.2");
  const auto eos = eos_from(p, "gas");
  EXPECT_NEAR(eos->evaluate(2.0, 3.0).pressure, 0.6667 * 2.0 * 3.0, 1e-12);  // (gamma-1) rho e
  EXPECT_EQ(eos->reference_density(), 1.2);
}

// ---- factory ------------------------------------------------------------------------------------

TEST(EosFactory, UnknownNameListsTheAllowedNames) {
  Parameters p;
  p.set("steel/eos", "Tillotson");
  const std::string message = error_message([&] { eos_from(p, "steel"); });
  EXPECT_NE(message.find("Tillotson"), std::string::npos) << message;
  EXPECT_NE(message.find("Mie-Gruneisen"), std::string::npos) << message;
  EXPECT_NE(message.find("steel/eos"), std::string::npos) << message;
}

TEST(EosFactory, NegativeC0IsRejectedWithItsRange) {
  Parameters p = Parameters::from_string(
      "subsection steel\n  set eos = Mie-Gruneisen\n  subsection Mie-Gruneisen\n"
      "    set c0 = -4570\n  end\nend\n");
  const std::string message = error_message([&] { eos_from(p, "steel"); });
  EXPECT_NE(message.find("steel/Mie-Gruneisen/c0"), std::string::npos) << message;
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed: ["), std::string::npos) << message;
}

TEST(EosFactory, DefaultIsMieGruneisenWithTheStudyConstants) {
  Parameters p;
  const auto eos = eos_from(p, "steel");
  EXPECT_EQ(eos->name(), "Mie-Gruneisen");
  EXPECT_EQ(eos->reference_density(), kRhoSteel);
  EXPECT_EQ(eos->initial_specific_internal_energy(), 0.0);
}

TEST(EosFactory, EveryDeclaredConstantHasUnitAndSource) {
  for (const std::string& name : eos_names()) {
    for (const ParameterSpec& spec : eos_parameter_specs(name)) {
      EXPECT_GT(std::string(spec.unit).size(), 0u) << name << "/" << spec.name;
      EXPECT_GT(std::string(spec.source).size(), 0u) << name << "/" << spec.name;
      EXPECT_LE(spec.min, spec.default_value) << name << "/" << spec.name;
      EXPECT_GE(spec.max, spec.default_value) << name << "/" << spec.name;
    }
  }
  for (const std::string& set : jwl_parameter_set_names()) {
    EXPECT_EQ(jwl_parameter_specs(set).size(), 9u) << set;
  }
}

}  // namespace
}  // namespace ringfrag
