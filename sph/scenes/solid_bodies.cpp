// Solid-body verification scenes on square/cubic lattices of spacing dx (as cylinders.cpp).
//
// Oscillating plate (Gray, Monaghan & Swift 2001, Comput. Methods Appl. Mech. Engrg. 190,
// 6641-6662): an elastic plate of length L and thickness H along x, plane strain,
// clamped at its left end, set moving in its first cantilever mode. Thin-plate theory gives
//   omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)),   k L = 1.875          (REFERENCE.md section 4)
// i.e. T = 0.254 s for L = 0.2 m, H = 0.02 m, rho = 1000 kg/m^3, E = 2 MPa, nu = 0.3975. The
// scene checks the artificial stress against the tensile instability: without it the particles
// in tension pair up (nearest-neighbour distance down to 0.82 dx at H/6 within a period, against
// 0.97 dx with it; tests/sph/check_oscillating_plate.py).
//
// Taylor bar (Johnson & Cook 1983, 7th Int. Symp. Ballistics; REFERENCE.md section 2): a 4340
// cylinder, 25.4 mm long, 7.62 mm in diameter, along z, its lower face on the rigid frictionless
// wall z = 0, moving at 208 m/s towards it. Its final length and mushroom diameter test the
// strength model at large strain and rate in the solver.
#include <cmath>
#include <iostream>
#include <sstream>

#include "sph/scene_outputs.hpp"
#include "sph/scene_registry.hpp"

namespace ringfrag::sph {
namespace {

/// Adds one lattice particle of material 0 with velocity v; returns its index.
template <int dim>
std::size_t add_point(Scene<dim>& scene, const Vec<dim>& x, const Vec<dim>& v, double dx,
                      std::uint64_t id) {
  const Material& m = *scene.materials[0];
  const double rho = m.reference_density();
  scene.particles.add(x, v, rho * std::pow(dx, dim), rho, m.initial_specific_internal_energy(),
                      scene.settings.smoothing_factor * dx, 0, Role::other, id,
                      m.initial_state(id, in_space(x)));
  return scene.particles.n_real - 1;
}

/// First cantilever mode shape, clamped at x = 0 (w = w' = 0), free at x = L (w'' = w''' = 0):
///   F(x) = (cos kx - cosh kx) - (cos kL + cosh kL) / (sin kL + sinh kL) (sin kx - sinh kx).
/// The '+' in (cos kL + cosh kL) is what makes w'' and w''' vanish at x = L (checked: at
/// kL = 1.875 both are below 3e-4 of their scale; a '-' there leaves w''(L) = -6.7 k^2).
double cantilever_mode(double x, double k, double length) {
  const double kl = k * length;
  const double ratio = (std::cos(kl) + std::cosh(kl)) / (std::sin(kl) + std::sinh(kl));
  return (std::cos(k * x) - std::cosh(k * x)) - ratio * (std::sin(k * x) - std::sinh(k * x));
}

}  // namespace

Scene<2> build_oscillating_plate(const Parameters& parameters, const ParticleFilter<2>&) {
  const char* source = "Gray, Monaghan & Swift 2001";
  Parameters p = parameters;
  const Scope geometry(p, "oscillating plate");
  const double length = geometry.get({"length", 0.2, 1e-4, 100, "m", source});
  const double thickness = geometry.get({"thickness", 0.02, 1e-5, 10, "m", source});
  const double kl = geometry.get(
      {"mode wave number", 1.875, 1.0, 2.0, "-", "k L of the first cantilever mode, ibid."});
  // V_f: tip speed / c0. Small to stay linear (tip amplitude V_f c0 / omega = 23 mm = 0.12 L at
  // 0.01).
  const double velocity_factor =
      geometry.get({"velocity factor", 0.01, 0.0, 0.5, "-", "V_f of Gray et al. 2001"});
  // The clamp holds the plate over more than the kernel support 2h = 2.4 dx, so that the first
  // free particles see a full support of clamped neighbours.
  const long clamp_layers = geometry.get_integer("clamp layers", 4, 1, 50);

  // The plate material of Gray et al.: rho = 1000, E = 2 MPa, nu = 0.3975, linear elastic.
  const ElasticSolid plate =
      elastic_solid_defaults(p, "plate", "oscillating plate", 2e6, 0.3975, 1000);
  const double youngs = plate.youngs_modulus, poisson = plate.poisson_ratio;
  const double rho0 = plate.density, c0 = plate.bulk_sound_speed;
  // Light artificial viscosity: without any (alpha = beta = 0) particle-scale noise grows until
  // the run fails at t = 0.25 s (H/6); alpha = 0.1 keeps it stable over 3 periods (tip amplitude
  // -0.5 %), and Monaghan's alpha = 1, beta = 2 changes the period by < 0.1 % and the amplitude
  // by -0.7 %. The lightest stable value interferes least with the elastic response; beta acts
  // on shocks only (there are none).
  set_default(p, "plate/sph/viscosity linear", "0.1");
  set_default(p, "plate/sph/viscosity quadratic", "0");
  set_default(p, "plate/sph/artificial stress", "0.3");  // epsilon of Gray et al. 2001

  Scene<2> s;
  s.name = "oscillating plate";
  // A whole number of particles across the thickness: the bending stiffness goes as H^3.
  const double requested = read_spacing(p, thickness / 10.0);
  require_particle_memory(length * thickness / (requested * requested), requested);
  const long across = std::max(1L, std::lround(thickness / requested));
  const double dx = thickness / static_cast<double>(across);
  if (std::fabs(dx - requested) > 1e-9 * requested) {
    std::cerr << "ringfrag-sph: note: oscillating plate: dx = " << requested << " m rounded to "
              << dx << " m (" << across << " particles across the thickness)\n";
  }
  s.settings = read_settings(p, dx);
  add_material(s, p, "plate");

  const double k = kl / length;
  const double omega = std::sqrt(youngs * thickness * thickness * std::pow(k, 4) /
                                 (12.0 * rho0 * (1.0 - poisson * poisson)));
  const double period = 2.0 * M_PI / omega;
  std::cerr << "ringfrag-sph: oscillating plate: thin-plate period T = " << period
            << " s (Gray et al. 2001), c0 = " << c0 << " m/s, tip speed " << velocity_factor * c0
            << " m/s\n";
  s.end_time = p.get_double_in("end time", 3.0 * period, 1e-12, 1e3);

  const long along = std::lround(length / dx);
  const double tip_mode = cantilever_mode(length, k, length);
  std::uint64_t id = 0;
  // Ids in creation order, along x within each row j. Snapshots keep memory order, so with
  // `sort interval = 0` the check script follows the tip column by snapshot index.
  for (long j = 0; j < across; ++j) {
    for (long i = -clamp_layers; i < along; ++i) {
      const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx - 0.5 * thickness);
      const bool clamped = x[0] < 0;
      Vec<2> v = Vec<2>::Zero();
      if (!clamped) v[1] = velocity_factor * c0 * cantilever_mode(x[0], k, length) / tip_mode;
      const std::size_t a = add_point(s, x, v, dx, id++);
      if (clamped) s.particles.fixed[a] = 1;
    }
  }
  return s;
}

Scene<3> build_taylor_bar(const Parameters& parameters, const ParticleFilter<3>&) {
  const char* source = "Johnson & Cook 1983 cylinder impact test (4340, Rc 30)";
  Parameters p = parameters;
  // The scene's material: 4340 with the Johnson & Cook 1983 constants; no damage, the scene
  // tests the strength model and the wall.
  set_default(p, "steel/eos", "Mie-Gruneisen");
  set_default(p, "steel/hardening", "JC paper");
  set_default(p, "steel/damage", "none");
  const Scope bar(p, "taylor bar");
  const double length = bar.get({"length", 25.4e-3, 1e-4, 10, "m", source});
  const double diameter = bar.get({"diameter", 7.62e-3, 1e-4, 10, "m", source});
  const double speed = bar.get({"impact velocity", 208, 0, 1e4, "m/s", source});

  Scene<3> s;
  s.name = "taylor bar";
  // D / 12 = 0.635 mm: 12 particles across, and L / dx = 40 exactly (L / D = 10 / 3).
  const double dx = read_spacing(p, diameter / 12.0);
  s.settings = read_settings(p, dx);
  s.end_time = p.get_double_in("end time", 80e-6, 1e-12, 1);
  add_material(s, p, "steel");

  const double radius = 0.5 * diameter;
  require_particle_memory(M_PI * radius * radius * length / std::pow(dx, 3), dx);
  const int n_xy = static_cast<int>(std::ceil(radius / dx));
  const Vec<3> velocity(0.0, 0.0, -speed);
  std::uint64_t id = 0;
  // Lattice points at (i + 1/2) dx: symmetric about the axis, the lowest layer at dx / 2 so the
  // lower face (z = 0) touches the wall and its mirror ghosts sit at -dx / 2.
  for (int k = 0; (k + 0.5) * dx < length; ++k) {
    for (int j = -n_xy; j < n_xy; ++j) {
      for (int i = -n_xy; i < n_xy; ++i) {
        const Vec<3> x((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
        if (std::hypot(x[0], x[1]) < radius) add_point(s, x, velocity, dx, id++);
      }
    }
  }
  s.boundaries.walls = {{2, 0.0, +1}};  // rigid frictionless anvil, the bar above it
  return s;
}

namespace {
const bool registered_0 = register_scene<2>("oscillating plate", {build_oscillating_plate});
const bool registered_1 =
    register_scene<3>("taylor bar", {build_taylor_bar, add_bar_dimensions_output});
}  // namespace

}  // namespace ringfrag::sph
