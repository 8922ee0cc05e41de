// Self-registration: the toy models of toy_models.cpp register themselves from this test
// program, outside the constitutive library, and are selected by name from case-file text like
// the built-in models; the material-point driver then runs them in uniaxial tension.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "test_support.hpp"
#include "tools/material_point/material_point.hpp"
#include "toy_models.hpp"

namespace ringfrag {
namespace {

/// Steel (Mie-Gruneisen, E = 212 GPa, nu = 0.29) with the two toy models, isothermal,
/// Y = 500 MPa and eps_f = 0.2.
std::unique_ptr<Material> toy_steel() {
  return test::steel(
      "set hardening = toy perfectly plastic\nset damage = toy linear\nset heating = isothermal\n"
      "subsection hardening\nset Y = 500e6\nend\n"
      "subsection damage\nset eps_f = 0.2\nend\n");
}

TEST(Registration, ToyModelsRegisterFromATestSourceFile) {
  ASSERT_TRUE(test::toy_models_registered());
  const auto m = toy_steel();
  EXPECT_EQ(m->hardening()->name(), test::kToyHardening);
  EXPECT_EQ(m->damage()->name(), test::kToyDamage);
  ASSERT_EQ(damage_parameter_specs(test::kToyDamage).size(), 1u);
  EXPECT_STREQ(damage_parameter_specs(test::kToyDamage)[0].name, "eps_f");
  ASSERT_EQ(hardening_parameter_specs(test::kToyHardening).size(), 1u);
  EXPECT_EQ(hardening_parameter_specs(test::kToyHardening)[0].default_value, 500e6);
}

TEST(Registration, ToyModelsInUniaxialTensionFlowAtYAndFailAtTheirFailureStrain) {
  // Quasi-static uniaxial stress, 3000 steps of 1e-4 to a true strain of 0.3. Perfectly plastic:
  // sigma_eq = Y = 500 MPa once yielded, at the strain Y / E = 500e6 / 212e9 = 0.0023585.
  // "toy linear" without softening: D = eps_p / eps_f = eps_p / 0.2, failure (D = D_c = 1) in
  // the step where eps_p reaches 0.2. (The axial strain there is not 0.2 + Y / E: the plastic
  // work raises the energy in the Mie-Gruneisen pressure, so the point dilates by 0.17 % of the
  // strain and d eps_p = 0.99828 d eps.)
  PathSettings path;
  path.max_strain = 0.3;
  path.steps = 3000;
  const auto samples = drive_material_point(*toy_steel(), path);
  ASSERT_TRUE(samples.back().failed);
  const PathSample& before = samples[samples.size() - 2];
  EXPECT_LT(before.plastic_strain, 0.2);
  EXPECT_GE(samples.back().plastic_strain, 0.2 - 1e-9);
  EXPECT_LT(samples.back().plastic_strain - before.plastic_strain, 1e-4);  // one step
  EXPECT_EQ(samples.back().damage, 1.0);
  EXPECT_NEAR(before.damage, before.plastic_strain / 0.2, 1e-12);
  EXPECT_NEAR(before.triaxiality, 1.0 / 3.0, 1e-6);
  int plastic = 0;
  for (const PathSample& s : samples) {
    if (s.failed || s.plastic_strain == 0) continue;
    ++plastic;
    EXPECT_NEAR(s.equivalent_stress, 500e6, 1e-9 * 500e6) << s.strain;
    EXPECT_NEAR(s.stress, 500e6, 1e-3 * 500e6) << s.strain;  // lateral stress iterated to ~0
  }
  EXPECT_GT(plastic, 1900);  // (0.2 - 0.0024) / 1e-4 = 1976 plastic steps
}

TEST(Registration, ToyDamageKeepsItsOwnHistoryFromItsDeclaredInitialValues) {
  // initial_state takes the model's declared variables: 0 steps, eps_f = 0.2 left. Ten
  // increments of 0.01 at eta = 1/3: D = 10 * 0.01 / 0.2 = 0.5, 10 steps, 0.2 - 0.1 = 0.1 left.
  // An eleventh at eta = -0.5 is cut off (eta < -1/3, Section 2.4): nothing changes.
  const auto m = toy_steel();
  MaterialState state = m->initial_state(0, Vector3::Zero());
  EXPECT_EQ(state.damage_variables[0], 0.0);
  EXPECT_EQ(state.damage_variables[1], 0.2);
  DamageInput in;
  in.plastic_strain_increment = 0.01;
  in.equivalent_stress = 500e6;
  in.triaxiality = 1.0 / 3.0;
  for (int n = 1; n <= 10; ++n) {
    in.plastic_strain = 0.01 * n;
    m->damage()->accumulate(in, state);
  }
  in.triaxiality = -0.5;
  m->damage()->accumulate(in, state);
  EXPECT_NEAR(state.damage, 0.5, 1e-15);
  EXPECT_EQ(state.damage_variables[0], 10.0);
  EXPECT_NEAR(state.damage_variables[1], 0.1, 1e-15);
}

TEST(Registration, UnknownNamesListTheToyModels) {
  const std::string damage = test::error_message([] { test::steel("set damage = Gurson\n"); });
  EXPECT_NE(damage.find("unknown model name 'Gurson' for parameter 'steel/damage'"),
            std::string::npos)
      << damage;
  EXPECT_NE(damage.find("allowed: 'none', "), std::string::npos) << damage;
  EXPECT_NE(damage.find("'toy linear'"), std::string::npos) << damage;
  EXPECT_NE(damage.find("'DRf'"), std::string::npos) << damage;
  const std::string hardening =
      test::error_message([] { test::steel("set hardening = JC wrong\n"); });
  EXPECT_NE(hardening.find("allowed: 'none', "), std::string::npos) << hardening;
  EXPECT_NE(hardening.find("'toy perfectly plastic'"), std::string::npos) << hardening;
}

TEST(Registration, NamesAreListedNoneFirstThenInByteOrder) {
  const std::vector<std::string> damage = damage_names();
  ASSERT_GE(damage.size(), 2u);
  EXPECT_EQ(damage.front(), "none");
  EXPECT_TRUE(std::is_sorted(damage.begin() + 1, damage.end()));
  const std::vector<std::string> hardening = hardening_choices();
  EXPECT_EQ(hardening.front(), "none");
  EXPECT_TRUE(std::is_sorted(hardening.begin() + 1, hardening.end()));
  const std::vector<std::string> eos = eos_names();
  EXPECT_TRUE(std::is_sorted(eos.begin(), eos.end()));
}

TEST(Registration, ANameCanBeRegisteredOnlyOnce) {
  EXPECT_THROW(damage_registry().add(test::kToyDamage, {{}, nullptr}), std::logic_error);
  EXPECT_THROW(hardening_registry().add("JC fit", {{}, nullptr}), std::logic_error);
  EXPECT_THROW(eos_registry().add("JWL", {{}, nullptr}), std::logic_error);
}

}  // namespace
}  // namespace ringfrag
