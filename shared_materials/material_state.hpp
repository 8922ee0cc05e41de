// History variables of one material point (an SPH particle or an FE quadrature point).
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "shared_materials/tensor.hpp"

namespace ringfrag {

/// Room for the internal variables of the damage model (beyond D); each model says what its
/// entries mean and declares their initial values (DamageModel::initial_variables).
constexpr std::size_t kDamageVariableCount = 2;
using DamageVariables = std::array<double, kDamageVariableCount>;

struct MaterialState {
  Tensor3 deviatoric_stress = Tensor3::Zero();  ///< s [Pa]
  double plastic_strain = 0;                    ///< equivalent plastic strain eps_p [-]
  double plastic_strain_rate = 0;               ///< d eps_p / dt of the last step [1/s]
  double temperature = 293.0;                   ///< [K]
  double damage = 0;                            ///< D [-] (Eq. 16)
  double plastic_work = 0;  ///< W = int sigma_eq d eps_p per unit volume [J/m^3] (Eq. 24)
  /// Local factor on the yield stress from the material's imperfection field
  /// (shared_materials/strength_imperfection.hpp); 1 for a uniform material [-].
  double strength_factor = 1;
  /// The damage model's own history (DRf: W_crit, Eq. 21). Material::initial_state sets the
  /// model's initial values; a state built otherwise starts at zero, so build states with it.
  DamageVariables damage_variables = {};
  /// Programmed burn: time the detonation front reaches this point [s]; -inf: burnt from t = 0.
  double lighting_time = -std::numeric_limits<double>::infinity();
  double burn_fraction = 0;  ///< largest burn fraction F reached (explosive) [-]
  bool failed = false;       ///< D >= D_c reached (Eq. 15)
};

}  // namespace ringfrag
