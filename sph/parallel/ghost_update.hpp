// What has changed on the real particles since their ghost copies were last refreshed: the
// Simulation refreshes its ghosts after the drift (kinematics) and after the material update
// (state), and the exchange of remote ghosts between ranks sends only what changed.
#pragma once

namespace ringfrag::sph {

enum class GhostUpdate {
  kinematics,  ///< after kick, drift, wrap and removal: position, velocity, active flag
  state,       ///< after the material update: density, h, sound speed, stress, R (and L)
  everything,  ///< ghosts just made
};

}  // namespace ringfrag::sph
