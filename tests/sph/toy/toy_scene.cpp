// A scene registered from outside the SPH library, as a new scene would be: one file, selected by
// name from the case file (tests/sph/toy/toy_column.prm), run by the unchanged ringfrag-sph
// driver (this file is linked into ringfrag-sph-toy with the toy models of
// tests/materials/toy_models.hpp).
//
// "toy stretching column": a 1D column of `steel` on [-L/2, L/2] stretched uniformly, v = k x at
// t = 0, free ends. Until the release waves from the ends arrive, its interior stays in uniaxial
// strain at the rate D = k / (1 + k t) (each particle keeps its velocity: the stress is uniform).
#include "sph/scene_registry.hpp"

namespace ringfrag::sph {
namespace {

Scene<1> build_toy_column(const Parameters& p, const ParticleFilter<1>&) {
  Scene<1> s = start_scene<1>("toy stretching column", p, 2e-3, 10e-6);
  const double dx = s.settings.particle_spacing;
  const double length = p.get_double_in("toy column/length", 0.2, 1e-3, 10);       // [m]
  const double rate = p.get_double_in("toy column/stretching rate", 1e4, 0, 1e7);  // k [1/s]
  add_material(s, p, "steel");
  const Material& steel = *s.materials[0];
  const double rho = steel.reference_density();
  std::uint64_t id = 0;
  for (double x = -0.5 * length + 0.5 * dx; x < 0.5 * length; x += dx, ++id) {
    s.particles.add(Vec<1>(x), Vec<1>(rate * x), rho * dx, rho,
                    steel.initial_specific_internal_energy(), s.settings.smoothing_factor * dx, 0,
                    Role::ring, id, steel.initial_state(id, in_space(Vec<1>(x))));
  }
  return s;
}

const bool registered = register_scene<1>("toy stretching column", {build_toy_column});

}  // namespace
}  // namespace ringfrag::sph
