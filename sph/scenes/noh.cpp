// Noh implosion (W. F. Noh 1987, J. Comput. Phys. 72, 78-120), 2D cylindrical: ideal gas of
// density rho0 and (almost) zero pressure, velocity -u0 r/|r| everywhere at t = 0. A shock
// leaves the centre at speed u0 (gamma - 1) / 2 (u0 / 3 for gamma = 5/3). Exact solution
// (cylindrical, Noh 1987 Section 5), with u0 = 1 and rho0 = 1:
//   r < r_s = t / 3:  rho = rho0 ((gamma + 1) / (gamma - 1))^2 = 16, u = 0,
//                     p = rho0 u0^2 (gamma + 1)^2 / (2 (gamma - 1)) = 16 / 3
//   r > r_s:          rho = rho0 (1 + u0 t / r), u = -u0, p = 0
// The scene is a disc of radius R on concentric rings of particles (ring k at (k + 1/2) dx,
// round(2 pi r_k / dx) particles on it, alternate rings turned by half a spacing): radially
// symmetric to the particle scale, unlike a square lattice. Free outer edge: the cold gas
// there carries no pressure, so the edge needs no boundary condition until the shock (or the
// edge's rarefaction, at the sound speed of the cold gas, ~0) gets there. Known artefact of the
// scheme (and of most others): wall heating at the centre, where the artificial viscosity of the
// first compression heats the gas too much and leaves its density below 16.
#include <cmath>

#include "sph/scene_outputs.hpp"
#include "sph/scene_registry.hpp"

namespace ringfrag::sph {

Scene<2> build_noh(const Parameters& parameters, const ParticleFilter<2>&) {
  const char* source = "Noh 1987, J. Comput. Phys. 72, 78";
  Parameters p = parameters;
  set_default(p, "gas/eos", "ideal gas");
  set_default(p, "gas/ideal gas/gamma", exact_number(5.0 / 3.0));  // Noh 1987: monatomic gas
  const Scope noh(p, "noh");
  const double radius = noh.get({"radius", 1.0, 1e-6, 1e6, "m",
                                 "disc radius; a shock at t/3 "
                                 "and an edge at R - t leave the pre-shock gas for t < 3 R / 4"});
  const double inflow = noh.get({"inflow speed", 1.0, 1e-6, 1e6, "m/s", source});
  // Noh's p0 is 0; a tiny positive one keeps the ideal gas's sound speed defined. 1e-6 of the
  // post-shock pressure 16/3 rho0 u0^2 changes the jump conditions by less than that.
  const double p0 = noh.get({"initial pressure", 1e-6, 0.0, 1e12, "Pa", source});

  Scene<2> s = start_scene<2>("noh", p, radius / 100.0, 0.6 * radius / inflow);
  const double dx = s.settings.particle_spacing;
  add_material(s, p, "gas");
  const Material& gas = *s.materials[0];
  const double gamma = p.get_double("gas/ideal gas/gamma");
  const double rho0 = gas.reference_density();
  const double e0 = p0 / ((gamma - 1.0) * rho0);
  // The cold inflow has no signal speed (c ~ 0, no acceleration, and the pair compression mu of
  // the viscosity's CFL term is measured only from the first step on): without a ceiling the
  // first step would be the whole run. A particle moves at most a CFL fraction of h per step.
  s.settings.max_time_step = s.settings.cfl * s.settings.smoothing_factor * dx / inflow;
  // Behind the shock the gas is 16x denser: h may shrink to h0 / 2 (the solver's floor).

  require_particle_memory(M_PI * radius * radius / (dx * dx), dx);
  const long rings = std::lround(radius / dx);
  std::uint64_t id = 0;
  for (long k = 0; k < rings; ++k) {
    const double r = (k + 0.5) * dx;
    const long n = std::max(1L, std::lround(2.0 * M_PI * r / dx));
    const double mass = rho0 * M_PI * (2.0 * k + 1.0) * dx * dx / static_cast<double>(n);
    for (long j = 0; j < n; ++j) {
      const double angle = 2.0 * M_PI * (j + 0.5 * static_cast<double>(k % 2)) / n;
      const Vec<2> unit(std::cos(angle), std::sin(angle));
      s.particles.add(r * unit, -inflow * unit, mass, rho0, e0, s.settings.smoothing_factor * dx, 0,
                      Role::other, id, gas.initial_state(id, in_space(Vec<2>(r * unit))));
      ++id;
    }
  }
  return s;
}

namespace {
const bool registered_0 = register_scene<2>("noh", {build_noh});
}  // namespace

}  // namespace ringfrag::sph
