// Two toy models that register themselves from outside the constitutive library, as a new model
// would: they prove that a model is one file (toy_models.cpp) and is selected by name from a case
// file like the built-in ones. Used by tests/materials/test_registration.cpp; linked into a test
// through the object library ringfrag_toy_models (tests/CMakeLists.txt), so other tests (an SPH
// scene) can select them too.
//
//   "toy linear" (damage)              dD = d eps_p / eps_f, eps_f constant; D_c = 1; no softening.
//                                      damage_variables: [0] the number of steps in which D grew
//                                      (initially 0), [1] eps_f minus the plastic strain counted so
//                                      far (initially eps_f).
//   "toy perfectly plastic" (hardening) sigma_y = Y, whatever the strain, rate and temperature.
#pragma once

namespace ringfrag::test {

inline constexpr const char* kToyDamage = "toy linear";
inline constexpr const char* kToyHardening = "toy perfectly plastic";
inline constexpr double kToyFailureStrainDefault = 0.2;  ///< default eps_f of "toy linear"
inline constexpr double kToyYieldStressDefault =
    500e6;  ///< default Y of "toy perfectly plastic" [Pa]

/// True once both toy models are in their registries (they register before main).
bool toy_models_registered();

}  // namespace ringfrag::test
