// The checkpoint field list of a material point's history (shared_materials/material_state.hpp):
// both solvers' checkpoints store it through this function.
#pragma once

#include "run_support/checkpoint_archive.hpp"
#include "shared_materials/material_state.hpp"

namespace ringfrag {

inline void transfer(Archive& a, MaterialState& s) {
  // A new history variable must be added here (and the checkpoint format version raised,
  // run_support/checkpoint_file.hpp), or a restart would silently reset it.
  static_assert(
      sizeof(MaterialState) == sizeof(Tensor3) + 8 * sizeof(double) + sizeof(DamageVariables) + 8,
      "MaterialState changed: update transfer(Archive&, MaterialState&)");
  a.io(s.deviatoric_stress);
  a.io(s.plastic_strain);
  a.io(s.plastic_strain_rate);
  a.io(s.temperature);
  a.io(s.damage);
  a.io(s.plastic_work);
  a.io(s.strength_factor);
  a.io(s.damage_variables);  // whatever the damage model keeps there
  a.io(s.lighting_time);
  a.io(s.burn_fraction);
  a.io(s.failed);
}

}  // namespace ringfrag
