// Radial return of the Material seam: consistency, volume preservation, elastic unloading and
// the convergence of the one-step prediction towards the Newton-Raphson solution.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "tools/material_point/material_point.hpp"

namespace ringfrag {
namespace {

/// One uniaxial-strain step of rate `axial_rate` at `density` (energy 0).
StressUpdate strain_step(const Material& m, MaterialState& state, double axial_rate, double dt,
                         double density = 7800) {
  DeformationStep step;
  step.rate_of_deformation(0, 0) = axial_rate;
  step.dt = dt;
  step.density = density;
  return m.update(step, state);
}

TEST(ReturnMapping, NewtonEndsOnTheYieldSurfaceWithinTheCutoff) {
  for (const char* hardening : {"JC fit", "CS fit", "RK"}) {
    const auto m = test::steel(std::string("set hardening = ") + hardening + "\n");
    MaterialState state = m->initial_state(0, Vector3::Zero());
    const double dt = 1e-7, rate = 5e4;  // strain increment 5e-3 per step, far beyond yield
    for (int n = 0; n < 20; ++n) strain_step(*m, state, rate, dt);
    // Consistency: sigma_eq = sigma_y(eps_p, d eps_p / dt, T at the start of the last step).
    MaterialState before = state;
    strain_step(*m, state, rate, dt);
    const double q = von_mises(state.deviatoric_stress);
    const double sigma_y = m->hardening()->yield_stress(
        state.plastic_strain, state.plastic_strain_rate, before.temperature);
    EXPECT_NEAR(q / sigma_y, 1.0, 1e-5) << hardening;
    EXPECT_GT(state.plastic_strain, before.plastic_strain);
  }
}

TEST(ReturnMapping, PlasticFlowPreservesVolume) {
  // Perfectly plastic (B = 0, no rate or heating term) with a purely density-dependent EOS
  // (gamma0 = 0): once yielding, sigma_xx = sigma_y is constant in uniaxial stress, so the
  // pressure sigma_y / 3 and hence the density stay constant: every further strain is isochoric.
  const auto m = test::steel(
      "set hardening = JC fit\nset heating = isothermal\n"
      "subsection hardening\nset B = 0\nset C = 0\nend\n"
      "subsection Mie-Gruneisen\nset gamma0 = 0\nend\n");
  PathSettings path;
  path.strain_rate = 1e-3;
  path.max_strain = 0.5;
  path.steps = 2000;
  const auto samples = drive_material_point(*m, path);
  const PathSample& early = samples[400];   // strain 0.1, yielded
  const PathSample& late = samples.back();  // strain 0.5
  EXPECT_GT(early.plastic_strain, 0.09);
  EXPECT_NEAR(late.density / early.density, 1.0, 1e-9);
  // Elastic volume change: rho / rho0 - 1 = mu with p = rho0 c0^2 mu = -sigma_y / 3 (tension
  // branch of Mie-Gruneisen): mu = -880e6 / 3 / (7800 * 4570^2) = -1.8007e-3.
  EXPECT_NEAR(late.density / 7800 - 1, -1.8007e-3, 2e-6);
  EXPECT_NEAR(late.stress, 880e6, 880e6 * 1e-6);
}

TEST(ReturnMapping, UnloadingIsElastic) {
  const auto m = test::steel("set hardening = JC fit\n");
  MaterialState state = m->initial_state(0, Vector3::Zero());
  const double dt = 1e-7, rate = 1e4;
  for (int n = 0; n < 50; ++n) strain_step(*m, state, rate, dt);  // 5 % strain, plastic
  const double plastic = state.plastic_strain;
  const Tensor3 s_loaded = state.deviatoric_stress;
  strain_step(*m, state, -rate, dt);  // unload by 1e-3 strain
  // Elastic step, no spin: s_xx changes by 2 G (2/3) de = (4/3) G de, G = 212e9 / 2.58.
  const double shear_modulus = 212e9 / (2 * 1.29);
  EXPECT_DOUBLE_EQ(state.plastic_strain, plastic);
  EXPECT_NEAR(state.deviatoric_stress(0, 0) - s_loaded(0, 0), -4.0 / 3.0 * shear_modulus * 1e-3,
              1e-6 * shear_modulus);
}

TEST(ReturnMapping, OneStepConvergesToNewtonAsTheIncrementShrinks) {
  // Same uniaxial-stress path (CS fit, 1e4 1/s, to 20 % strain) with 25, 100, 400 steps: the
  // one-step prediction lags by one increment, so its difference from Newton falls about 4x for
  // every 4x smaller increment.
  double previous = 0;
  for (int steps : {25, 100, 400}) {
    PathSettings path;
    path.strain_rate = 1e4;
    path.max_strain = 0.2;
    path.steps = steps;
    const auto newton = drive_material_point(*test::steel("set return mapping = Newton\n"), path);
    const auto one = drive_material_point(*test::steel("set return mapping = one-step\n"), path);
    const double difference = std::fabs(newton.back().stress - one.back().stress);
    if (previous > 0) {
      EXPECT_LT(difference, previous / 2.5) << steps << " steps";
    }
    previous = difference;
  }
  EXPECT_LT(previous, 5e6);
}

TEST(ReturnMapping, JaumannAndHughesWingetRotateAStressWithoutChangingIt) {
  // A pure spin rotates the deviatoric stress: its invariant sigma_eq is unchanged (exactly for
  // Hughes-Winget, to second order in W dt for Jaumann).
  for (const char* rate : {"Hughes-Winget", "Jaumann"}) {
    const auto m = test::steel(std::string("set objective rate = ") + rate + "\n");
    MaterialState state = m->initial_state(0, Vector3::Zero());
    state.deviatoric_stress << 200e6, 50e6, 0, 50e6, -100e6, 0, 0, 0, -100e6;
    const double q0 = von_mises(state.deviatoric_stress);
    DeformationStep step;
    step.spin << 0, 1e4, 0, -1e4, 0, 0, 0, 0, 0;
    step.dt = 1e-6;
    step.density = 7800;
    m->update(step, state);
    // W dt = 1e-2: Jaumann's forward step grows the norm by O((W dt)^2) = O(1e-4).
    EXPECT_NEAR(von_mises(state.deviatoric_stress) / q0, 1.0, rate[0] == 'H' ? 1e-14 : 3e-4);
    EXPECT_NEAR(state.deviatoric_stress.trace(), 0.0, 1e-9 * q0);
  }
}

}  // namespace
}  // namespace ringfrag
