// Colliding rubber rings (Gray, Monaghan & Swift 2001, Comput. Methods Appl. Mech. Engrg. 190,
// 6641-6662, after Monaghan 2000, J. Comput. Phys. 159, 290): two elastic rings, plane strain,
// inner radius 3 cm, outer radius 4 cm, side by side along x, flying at each other at
// v = V_f c0 each (V_f = 0.059), Poisson ratio 0.3975, artificial stress epsilon = 0.3, n = 4.
// The paper's elastic constants are E = 1e7 and rho = 1 in its (CGS) units; the scene reads them
// as E = 1e7 dyn/cm^2 = 1 MPa and rho0 = 1 g/cm^3 = 1000 kg/m^3 (c0 = sqrt(K / rho0) = 40.3 m/s,
// v = 2.38 m/s). For a linear elastic body only nu, V_f and the geometry matter: the motion in
// units of (ro, ro / c0) is the same for any E and rho0. The values were taken from the paper's
// re-implementation in PySPH (examples/solid_mech/rings.py: E = 1e7, nu = 0.3975, rho0 = 1,
// u = 0.059 c0, centres 82 mm apart) as the paper itself was not at hand.
// The rings hit, flatten, and bounce apart as two whole rings; without the artificial stress
// the tensile instability tears them (particles clump and the rings break up where they are
// stretched). There is no contact algorithm: where the rings touch, their particles are SPH
// neighbours like any others, as in the paper.
#include <cmath>
#include <iostream>

#include "sph/scene_outputs.hpp"
#include "sph/scene_registry.hpp"

namespace ringfrag::sph {

Scene<2> build_rubber_rings(const Parameters& parameters, const ParticleFilter<2>&) {
  const char* source = "Gray, Monaghan & Swift 2001";
  Parameters p = parameters;
  const Scope rings(p, "rubber rings");
  const double inner = rings.get({"inner radius", 0.03, 1e-5, 10, "m", source});
  const double outer = rings.get({"outer radius", 0.04, 1e-5, 10, "m", source});
  if (!(outer > inner)) {
    throw InputError("rubber rings: 'rubber rings/outer radius' must exceed 'inner radius'");
  }
  const double gap =
      rings.get({"gap", 2e-3, 0, 10, "m",
                 "between the outer surfaces; PySPH's rings.py (centres 82 mm apart)"});
  const double velocity_factor =
      rings.get({"velocity factor", 0.059, 0, 1, "-", "V_f = v / c0 of each ring, ibid."});

  const ElasticSolid rubber = elastic_solid_defaults(p, "rubber", "rubber rings", 1e6, 0.3975,
                                                     1000);  // see the header comment
  // Monaghan 1992's alpha = 1, beta = 2 (the solver's default, the paper's viscosity is not
  // known here); artificial stress on, as in the paper.
  set_default(p, "rubber/sph/artificial stress", "0.3");  // epsilon of Gray et al. 2001
  // The paper's (uncorrected) SPH velocity gradient. With the Randles-Libersky correction (the
  // solver's default for strength materials) the rings tore at their flanks at dx = 1 mm (5
  // fragments at 50 ms, artificial stress on); without it they bounce as two whole rings
  // (docs/hard_cases.md).
  set_default(p, "gradient correction", "false");

  const double c0 = rubber.bulk_sound_speed;
  const double speed = velocity_factor * c0;
  // Default end: the rings close the gap, stay in touch for ~35 ro / c0 (they flatten and
  // recover as whole rings, measured at dx = 2 mm) and fly apart; 50 ro / c0 (50 ms) leaves them
  // apart by more than the kernel support.
  Scene<2> s = start_scene<2>("rubber rings", p, 1e-3, 50.0 * outer / c0);
  const double dx = s.settings.particle_spacing;
  add_material(s, p, "rubber");
  const Material& m = *s.materials[0];
  const double rho0 = m.reference_density();
  std::cerr << "ringfrag-sph: rubber rings: c0 = " << c0 << " m/s, each ring at " << speed
            << " m/s\n";

  // Lattice points at (i + 1/2) dx about each ring's centre (symmetric about both axes), ring
  // particles (the fragment detector follows them): ids [0, n) the left ring, [n, 2n) the right.
  require_particle_memory(2 * M_PI * (outer * outer - inner * inner) / (dx * dx), dx);
  const int n_half = static_cast<int>(std::ceil(outer / dx));
  std::uint64_t id = 0;
  for (const int side : {-1, +1}) {
    const Vec<2> centre(side * (outer + 0.5 * gap), 0.0);
    const Vec<2> velocity(-side * speed, 0.0);
    for (int j = -n_half; j < n_half; ++j) {
      for (int i = -n_half; i < n_half; ++i) {
        const Vec<2> offset((i + 0.5) * dx, (j + 0.5) * dx);
        const double r = offset.norm();
        if (r < inner || r >= outer) continue;
        s.particles.add(centre + offset, velocity, rho0 * dx * dx, rho0,
                        m.initial_specific_internal_energy(), s.settings.smoothing_factor * dx, 0,
                        Role::ring, id, m.initial_state(id, in_space(Vec<2>(centre + offset))));
        ++id;
      }
    }
  }
  return s;
}

namespace {
const bool registered_0 = register_scene<2>("rubber rings", {build_rubber_rings});
}  // namespace

}  // namespace ringfrag::sph
