// Damage models against their closed-form integrals and the switches of Section 2.4 / 4.5.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "tools/material_point/failure_strain.hpp"

namespace ringfrag {
namespace {

std::unique_ptr<DamageModel> damage_model(const std::string& name, const std::string& constants,
                                          const std::string& switches = "") {
  const Parameters p = Parameters::from_string("subsection steel\n" + switches +
                                               "subsection damage\n" + constants + "end\nend\n");
  const Scope steel(p, "steel");
  return make_damage(name, steel.sub("damage"), steel, 212e9, 0.29);
}

/// A point at rest as Material::initial_state makes it (the model's own variables initialised).
MaterialState fresh_state(const DamageModel& model) {
  MaterialState state;
  state.damage_variables = model.initial_variables();
  return state;
}

/// One quasi-static (1e-3 1/s) step at 293 K ending at plastic strain `strain`.
DamageInput step_input(double increment, double strain, double stress, double eta, double work) {
  DamageInput in;
  in.plastic_strain_increment = increment;
  in.plastic_strain = strain;
  in.plastic_strain_rate = 1e-3;
  in.equivalent_stress = stress;
  in.triaxiality = eta;
  in.temperature = 293;
  in.plastic_work = work;
  return in;
}

/// Accumulates `steps` equal increments of a constant stress path; returns the final damage.
double integrate(const DamageModel& model, double total_strain, int steps, double stress,
                 double eta, MaterialState& state) {
  const double de = total_strain / steps;
  for (int n = 1; n <= steps; ++n) {
    state.plastic_work += stress * de;
    model.accumulate(step_input(de, n * de, stress, eta, state.plastic_work), state);
  }
  return state.damage;
}

TEST(Damage, JohnsonCookFailsAtItsFractureStrainInUniaxialTension) {
  // Quasi-static (rate* < 1 counts as 1), room temperature, eta = 1/3 in uniaxial stress:
  // eps_f = D1 + D2 exp(D3 / 3) = 0.05 + 3.44 exp(-0.706667) = 0.05 + 3.44 * 0.493286 = 1.746903.
  const auto m = test::steel(
      "set damage = JCf\nset heating = isothermal\n"
      "subsection damage\nset c = 0\nend\n");
  PathSettings path;
  path.max_strain = 2.0;
  path.steps = 4000;
  const auto samples = drive_material_point(*m, path);
  ASSERT_TRUE(samples.back().failed);
  EXPECT_NEAR(samples[samples.size() - 2].triaxiality, 1.0 / 3.0, 1e-6);
  const double before = samples[samples.size() - 2].plastic_strain;
  EXPECT_LT(before, 1.746903);
  EXPECT_GE(samples.back().plastic_strain, 1.746903 - 1e-9);
}

TEST(Damage, TriaxialityCutoffStopsAccumulationBelowMinusOneThird) {
  for (const char* name : {"JCf", "LEf", "DRf"}) {
    const auto on = damage_model(name, "set eps_crit = 0\n", "set triaxiality cutoff = true\n");
    const auto off = damage_model(name, "set eps_crit = 0\n", "set triaxiality cutoff = false\n");
    MaterialState a = fresh_state(*on), b = fresh_state(*off);
    integrate(*on, 0.2, 100, 1.2e9, -0.5, a);
    integrate(*off, 0.2, 100, 1.2e9, -0.5, b);
    EXPECT_EQ(a.damage, 0.0) << name;
    EXPECT_GT(b.damage, 0.0) << name;
  }
}

TEST(Damage, ThresholdStrainDelaysAccumulation) {
  const auto model =
      damage_model("JCf", "", "set damage threshold = true\nset threshold strain = 0.1\n");
  MaterialState state = fresh_state(*model);
  integrate(*model, 0.1, 100, 1e9, 1.0 / 3.0, state);
  EXPECT_EQ(state.damage, 0.0);
  // Beyond the threshold JCf accumulates d eps / eps_f: 0.1 / 1.746903 over the next 0.1.
  const double de = 1e-3;
  for (int n = 1; n <= 100; ++n)
    model->accumulate(step_input(de, 0.1 + n * de, 1e9, 1.0 / 3.0, 0), state);
  EXPECT_NEAR(state.damage, 0.1 / 1.7469030, 1e-8);  // eps_f to 8 digits
}

TEST(Damage, LemaitreMatchesItsClosedFormUnderConstantStress) {
  // Constant sigma_eq and eta: dD/d eps = K (1 - D)^(-2t), K = (1/D_c)(sigma^2 R_nu / (2 E S))^t,
  // so 1 - (1 - D)^(2t+1) = (2t + 1) K eps. With sigma = 1.2 GPa, eta = 1/3, nu = 0.29, E = 212
  // GPa, S = 40 MPa, t = 1.5, D_c = 0.9: R_nu = 0.86 + 0.14 = 1.0000 (2/3 * 1.29 + 3 * 0.42 / 9),
  // sigma^2 R_nu / (2 E S) = 1.44e18 / 1.696e19 = 0.0849057, K = 0.0247396 / 0.9 = 0.0274885.
  const auto model = damage_model("LEf", "set S = 40e6\nset t = 1.5\nset D_c = 0.9\n");
  const double r_nu = 2.0 / 3.0 * 1.29 + 3.0 * 0.42 / 9.0;
  const double k = std::pow(1.2e9 * 1.2e9 * r_nu / (2 * 212e9 * 40e6), 1.5) / 0.9;
  EXPECT_NEAR(k, 0.0274885, 1e-6);
  for (double strain : {0.5, 2.0, 5.0}) {
    MaterialState state = fresh_state(*model);
    const double d = integrate(*model, strain, 50, 1.2e9, 1.0 / 3.0, state);
    const double closed_form = 1.0 - std::pow(1.0 - 4.0 * k * strain, 1.0 / 4.0);
    EXPECT_NEAR(d, closed_form, 1e-12) << strain;
  }
}

TEST(Damage, DolinskiRittelMatchesItsClosedFormUnderConstantStress) {
  // Constant sigma: W = sigma eps, W_crit = sigma eps_crit, D = sigma (eps - eps_crit) / (W_frac -
  // W_crit). sigma = 1 GPa, eps_crit = 0.2, W_frac = 1.2 GJ/m^3: D = (eps - 0.2) / 1.0.
  const auto model = damage_model("DRf", "set eps_crit = 0.2\nset W_frac = 1.2e9\n");
  MaterialState state = fresh_state(*model);
  integrate(*model, 0.15, 30, 1e9, 0.5, state);
  EXPECT_EQ(state.damage, 0.0);
  EXPECT_LT(state.damage_variables[0], 0.0);  // W_crit: no onset yet
  state = fresh_state(*model);
  integrate(*model, 0.7, 140, 1e9, 0.5, state);  // the onset falls inside a step (0.2 = 40 de)
  EXPECT_NEAR(state.damage, 0.5, 1e-12);
  EXPECT_NEAR(state.damage_variables[0], 0.2e9, 1.0);  // W_crit = sigma eps_crit
}

TEST(Damage, DolinskiRittelStartsBeforeItsOnsetInEveryInitialState) {
  // Material::initial_state takes the model's declared initial W_crit (negative: not reached),
  // whatever the initial damage.
  const auto m = test::steel("set damage = DRf\nset initial damage max = 0.3\n");
  for (std::uint64_t id : {0u, 1u, 12345u})
    EXPECT_LT(m->initial_state(id, Vector3::Zero()).damage_variables[0], 0);
  const DamageVariables zero{};
  EXPECT_EQ(test::steel("set damage = LEf\n")->initial_state(0, Vector3::Zero()).damage_variables,
            zero);
}

TEST(Damage, DolinskiRittelSofteningInTheFullStressUpdate) {
  // Perfectly plastic (sigma_y = A = 880 MPa), isothermal, uniaxial stress, b = 1: the actual
  // stress is sigma_y (1 - D) (Eq. 22), so dD/d eps = sigma_y (1 - D) / (W_frac - W_crit) and
  // D = 1 - exp(-sigma_y (eps - eps_c) / (W_frac - sigma_y eps_c)).
  // eps_c = 0.1, W_frac = 0.968 GJ/m^3: W_frac - W_crit = 0.88 GJ/m^3, D(1.1) = 1 - e^-1.
  const auto m = test::steel(
      "set hardening = JC fit\nset heating = isothermal\nset damage = DRf\n"
      "subsection hardening\nset B = 0\nset C = 0\nend\n"
      "subsection damage\nset eps_crit = 0.1\nset W_frac = 0.968e9\nset b = 1\nend\n");
  PathSettings path;
  path.max_strain = 1.2;
  path.steps = 12000;
  const auto samples = drive_material_point(*m, path);
  for (const auto& s : samples) {
    if (s.plastic_strain < 1.1) continue;
    const double expected = 1.0 - std::exp(-880e6 * (s.plastic_strain - 0.1) / 0.88e9);
    EXPECT_NEAR(s.damage, expected, 2e-3);  // damage lags one step in the softening: O(d eps)
    EXPECT_NEAR(s.equivalent_stress / 880e6, 1.0 - s.damage, 2e-3);
    break;
  }
}

TEST(Damage, CouplingFactorOfEquation25) {
  // C_D = 1 - (D/D_c)^(1/c): D/D_c = 0.5, c = 0.3 -> 1 - 2^(-10/3) = 1 - 0.0992126 = 0.9007874.
  EXPECT_NEAR(coupling_factor(0.125, 0.25, 0.3), 0.9007874, 1e-7);
  EXPECT_NEAR(coupling_factor(0.5, 1.0, 1.0), 0.5, 1e-15);  // classical damage mechanics
  EXPECT_EQ(coupling_factor(0.99, 1.0, 0.0), 1.0);          // c = 0: no coupling
  EXPECT_EQ(coupling_factor(1.0, 1.0, 0.3), 0.0);
}

TEST(Damage, FailedPointCarriesNoDeviatoricStressAndNoTension) {
  const auto m = test::steel("set damage = JCf\n");
  MaterialState state = m->initial_state(0, Vector3::Zero());
  state.damage = 0.999999;
  DeformationStep step;
  step.rate_of_deformation = Vector3(1e4, -0.3e4, -0.3e4).asDiagonal();
  step.dt = 1e-6;
  step.density = 7700;  // expanded: the EOS gives tension
  StressUpdate u = m->update(step, state);
  ASSERT_TRUE(state.failed);
  EXPECT_EQ(u.cauchy_stress, Tensor3::Zero());  // tension dropped, deviator zero
  step.density = 7900;                          // compressed: pressure is kept
  u = m->update(step, state);
  EXPECT_GT(u.pressure, 0.0);
  EXPECT_NEAR(u.cauchy_stress(0, 1), 0.0, 0.0);
  EXPECT_DOUBLE_EQ(u.cauchy_stress(0, 0), -u.pressure);
  EXPECT_DOUBLE_EQ(u.cauchy_stress(1, 1), -u.pressure);
}

TEST(Damage, InitialDamageIsScaledByTheCriticalDamage) {
  // Eq. 31 on the D/D_c scale: mean D0 = D0_max D_c / 3 for LEf with D_c = 0.25, D0_max = 0.3.
  const auto m = test::steel(
      "set damage = LEf\nset initial damage max = 0.3\nset seed = 7\n"
      "subsection damage\nset D_c = 0.25\nend\n");
  double sum = 0;
  const int n = 200000;
  for (int id = 0; id < n; ++id) sum += m->initial_state(id, Vector3::Zero()).damage;
  // Standard error of the mean: 0.075 sqrt(4/45 / n) = 5e-5.
  EXPECT_NEAR(sum / n, 0.3 * 0.25 / 3.0, 2.5e-4);
}

TEST(Damage, UnknownModelNameIsRejectedWithTheAllowedNames) {
  try {
    test::steel("set damage = Gurson\n");
    FAIL();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'Gurson'"), std::string::npos);
    EXPECT_NE(message.find("'steel/damage'"), std::string::npos);
    EXPECT_NE(message.find("'LEf'"), std::string::npos);
  }
}

}  // namespace
}  // namespace ringfrag

namespace ringfrag {
namespace {

TEST(Damage, DefaultLemaitreAndDolinskiRittelFailWhereJohnsonCookFails) {
  // The calibration target (docs/damage_calibration.md): quasi-static, isothermal uniaxial
  // tension at 293 K with the baseline CS hardening and coupling c = 0.3; JCf fails there at
  // eps_f = D1 + D2 exp(D3 / 3) = 1.746903 (Johnson & Cook 1985 constants).
  PathSettings path;
  path.max_strain = 3.0;
  path.steps = 6000;
  for (const char* name : {"LEf", "DRf"}) {
    const auto m = test::steel(std::string("set hardening = CS fit\nset heating = isothermal\n") +
                               "set damage = " + name + "\n");
    EXPECT_NEAR(failure_plastic_strain(*m, path), 1.746903, 0.01 * 1.746903) << name;
  }
}

}  // namespace
}  // namespace ringfrag
