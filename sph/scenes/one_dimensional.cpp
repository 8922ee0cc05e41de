// 1D verification scenes: Sod shock tube, symmetric plate impact, detonation run.
#include <algorithm>
#include <cmath>

#include "sph/scene_outputs.hpp"
#include "sph/scene_registry.hpp"

namespace ringfrag::sph {
namespace {

/// Adds particles of material `index` on [lower, upper) at spacing dx, all with one state.
void add_slab(Scene<1>& scene, int index, Role role, double lower, double upper, double dx,
              double velocity, double specific_energy, double smoothing_factor,
              std::uint64_t& next_id) {
  const Material& m = *scene.materials[index];
  const double rho = m.reference_density();
  require_particle_memory((upper - lower) / dx, dx);
  for (double x = lower + 0.5 * dx; x < upper; x += dx) {
    const std::uint64_t id = next_id++;
    scene.particles.add(Vec<1>(x), Vec<1>(velocity), rho * dx, rho, specific_energy,
                        smoothing_factor * dx, index, role, id,
                        m.initial_state(id, in_space(Vec<1>(x))));
  }
}

}  // namespace

// Sod 1978: left rho = 1, p = 1; right rho = 0.125, p = 0.1 (ideal gas, gamma 1.4), diaphragm at
// x = 0, walls at -0.5 and 0.5, t = 0.2. Equal-mass particles (8 dx on the right). The jump is
// smoothed over a width w = dx_right / 2 (rho and p follow 1 / (1 + exp(x / w))): a sharp jump in
// density between particles of very different h leaves a few particles with a spurious
// pressure blip at the contact (Price 2008 smooths likewise).
Scene<1> build_sod(const Parameters& p, const ParticleFilter<1>&) {
  Scene<1> s = start_scene<1>("sod", p, 2.5e-3, 0.2);
  const double dx = s.settings.particle_spacing;
  require_particle_memory(1.0 / dx, dx);  // the tube is 1 m long, the right side less dense
  add_material(s, p, "gas");
  const Material& gas = *s.materials[0];
  const double gamma = p.get_double_in("gas/ideal gas/gamma", 1.4, 1.001, 10);
  const double p_left = p.get_double_in("sod/left pressure", 1.0, 1e-12, 1e12);
  const double p_right = p.get_double_in("sod/right pressure", 0.1, 1e-12, 1e12);
  const double rho_left = gas.reference_density();
  const double rho_right = p.get_double_in("sod/right density", 0.125, 1e-12, 1e6);
  const double mass = rho_left * dx;
  const double width = 0.5 * mass / rho_right;
  auto step = [&](double x, double left, double right) {
    return right + (left - right) / (1.0 + std::exp(std::clamp(x / width, -50.0, 50.0)));
  };
  // Place particle k where the cumulative mass from the left wall reaches (k + 1/2) m.
  const int samples = 200000;
  const double h_factor = s.settings.smoothing_factor;
  double cumulative = 0, x = -0.5, next = 0.5 * mass;
  const double du = 1.0 / samples;
  std::uint64_t id = 0;
  for (int i = 0; i < samples; ++i, x += du) {
    const double rho = step(x + 0.5 * du, rho_left, rho_right);
    while (cumulative + rho * du >= next) {
      const double xp = x + (next - cumulative) / rho;
      const double pressure = step(xp, p_left, p_right), density = step(xp, rho_left, rho_right);
      s.particles.add(Vec<1>(xp), Vec<1>(0.0), mass, density, pressure / ((gamma - 1) * density),
                      h_factor * mass / density, 0, Role::other, id,
                      gas.initial_state(id, in_space(Vec<1>(xp))));
      ++id;
      next += mass;
    }
    cumulative += rho * du;
  }
  s.boundaries.walls = {{0, -0.5, +1}, {0, 0.5, -1}};
  s.settings.max_smoothing_growth = 10.0;  // the right state is 8x less dense
  return s;
}

// Two steel plates of thickness T meet at x = 0 with velocities +v/2 and -v/2.
Scene<1> build_plate_impact(const Parameters& p, const ParticleFilter<1>&) {
  Scene<1> s = start_scene<1>("plate impact", p, 0.05e-3, 1.0e-6);
  const double dx = s.settings.particle_spacing;
  const double thickness = p.get_double_in("plate impact/thickness", 10e-3, 1e-6, 10);
  const double speed = p.get_double_in("plate impact/impact velocity", 500, 0, 1e4);
  add_material(s, p, "steel");
  std::uint64_t id = 0;
  const double e0 = s.materials[0]->initial_specific_internal_energy();
  add_slab(s, 0, Role::other, -thickness, 0, dx, 0.5 * speed, e0, s.settings.smoothing_factor, id);
  add_slab(s, 0, Role::other, 0, thickness, dx, -0.5 * speed, e0, s.settings.smoothing_factor, id);
  return s;
}

// A Composition B column [0, L) lit at x = 0 (programmed burn), free ends.
Scene<1> build_detonation(const Parameters& p, const ParticleFilter<1>&) {
  Scene<1> s = start_scene<1>("detonation", p, 0.5e-3, 10e-6);
  const double dx = s.settings.particle_spacing;
  const double length = p.get_double_in("detonation/length", 0.1, 1e-4, 10);
  add_material(s, p, "explosive");
  std::uint64_t id = 0;
  const double e0 = s.materials[0]->initial_specific_internal_energy();
  add_slab(s, 0, Role::explosive, 0, length, dx, 0, e0, s.settings.smoothing_factor, id);
  const ProgrammedBurn* burn = s.materials[0]->burn();
  if (!burn) throw InputError("detonation: 'explosive/programmed burn' must be on");
  for (std::size_t a = 0; a < s.particles.n_real; ++a) {
    const Vector3 x(s.particles.position[a][0], 0, 0);
    s.particles.history[a].lighting_time = burn->lighting_time(x);
  }
  return s;
}

namespace {
const bool registered_0 = register_scene<1>("sod", {build_sod, add_profile_output});
const bool registered_1 =
    register_scene<1>("plate impact", {build_plate_impact, add_profile_output});
const bool registered_2 = register_scene<1>("detonation", {build_detonation, add_profile_output});
}  // namespace

}  // namespace ringfrag::sph
