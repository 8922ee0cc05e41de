// Builders of the ring scenes: the 3D ring on its charge (with the bore pressure it records), the
// ring alone loaded on its bore by the analytic JWL-isentrope pressure (BorePressure, the
// solver-comparison scene, loading mode (a)), and the 2D plane-strain section (the Gurney check,
// an infinitely long cylinder).
// Ring and charge on one cubic (square) lattice of spacing dx, as in the study (Section 2.7):
// lattice points at (i + 1/2) dx in x and y (symmetric about the axis) and (k + 1/2) dx in z
// (the ring's lower face at z = 0). Steel where ri <= r < ro and 0 <= z < h; Composition B where
// r < ri and -x1 <= z < h + x2 (REFERENCE.md section 1).
#include <cmath>
#include <memory>

#include "run_support/ring_dimensions.hpp"
#include "shared_materials/bore_pressure.hpp"
#include "sph/scene_outputs.hpp"
#include "sph/scene_registry.hpp"

namespace ringfrag::sph {
namespace {

/// Adds one lattice particle of material `index`.
template <int dim>
void add_point(Scene<dim>& scene, const Vec<dim>& x, double dx, int index, Role role,
               std::uint64_t id) {
  const Material& m = *scene.materials[index];
  const double rho = m.reference_density();
  const double volume = std::pow(dx, dim);
  ringfrag::MaterialState state = m.initial_state(id);
  if (const ProgrammedBurn* burn = m.burn()) {
    Vector3 x3 = Vector3::Zero();
    x3.head<dim>() = x;
    state.lighting_time = burn->lighting_time(x3);
  }
  scene.particles.add(x, Vec<dim>::Zero(), rho * volume, rho, m.initial_specific_internal_energy(),
                      scene.settings.smoothing_factor * dx, index, role, id, state);
}

/// Copy of the case with the detonation point defaulting to `point` (m).
Parameters with_default_detonation_point(const Parameters& p, const std::string& point) {
  Parameters copy = p;
  if (!copy.has("explosive/programmed burn/detonation point")) {
    copy.set("explosive/programmed burn/detonation point", point);
  }
  if (!copy.has("explosive/eos")) copy.set("explosive/eos", "JWL");
  return copy;
}

/// Copy of the case with the study's uncorrected velocity gradient (Eq. 1) as its default. With
/// the Randles-Libersky correction (the solver's default for strength materials) the 1:1 ring
/// without damage broke into 8 pieces at 110 us, which a ring without a fracture model must not
/// do (the study's Figure 1); uncorrected it stays one piece to 120 us (docs/sph.md, "Velocity-
/// gradient correction in the rings").
Parameters with_uncorrected_gradient(const Parameters& p) {
  Parameters copy = p;
  set_default(copy, "gradient correction", "false");
  return copy;
}

}  // namespace

Scene<3> build_ring(const Parameters& parameters) {
  const ringfrag::RingDimensions d = read_ring_dimensions(parameters);
  // Point initiation on the axis at the free end of the 45 mm extension (REFERENCE.md section 1).
  const Parameters p = with_default_detonation_point(
      with_uncorrected_gradient(parameters), "0, 0, " + std::to_string(-d.charge_extension_left));
  Scene<3> s = start_scene<3>("ring", p, 1.5e-3, 120e-6);
  const double dx = s.settings.particle_spacing;
  add_material(s, p, "steel");
  add_material(s, p, "explosive");

  const int n_xy = static_cast<int>(std::ceil(d.outer_radius / dx));
  const int k_lo = static_cast<int>(std::floor(-d.charge_extension_left / dx));
  const int k_hi = static_cast<int>(std::ceil((d.height + d.charge_extension_right) / dx));
  std::uint64_t id = 0;
  for (int k = k_lo; k < k_hi; ++k) {
    for (int j = -n_xy; j < n_xy; ++j) {
      for (int i = -n_xy; i < n_xy; ++i) {
        const Vec<3> x((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
        const double r = std::hypot(x[0], x[1]);
        const bool in_ring_height = x[2] >= 0 && x[2] < d.height;
        const bool in_charge =
            x[2] >= -d.charge_extension_left && x[2] < d.height + d.charge_extension_right;
        if (r >= d.inner_radius && r < d.outer_radius && in_ring_height) {
          add_point(s, x, dx, 0, Role::ring, id++);
        } else if (r < d.inner_radius && in_charge) {
          add_point(s, x, dx, 1, Role::explosive, id++);
        }
      }
    }
  }
  // Far-away products no longer act on the ring: remove them (domain box, case parameters).
  const Scope ring(p, "ring");
  const double radius = ring.get({"domain radius", 4.0 * d.outer_radius, 1e-3, 100, "m",
                                  "particles beyond it are removed (default 4 ro)"});
  const double margin = ring.get({"domain axial margin", 2.0 * d.outer_radius, 0, 100, "m",
                                  "beyond the charge ends (default 2 ro)"});
  s.boundaries.domain_lower = Vec<3>(-radius, -radius, -d.charge_extension_left - margin);
  s.boundaries.domain_upper = Vec<3>(radius, radius, d.height + d.charge_extension_right + margin);
  jitter_lattice(s, p);
  return s;
}

Scene<3> build_ring_pressure(const Parameters& parameters) {
  // The same formulation as the ring on its charge, so the two loadings compare like for like.
  const Parameters p = with_uncorrected_gradient(parameters);
  const ringfrag::RingDimensions d = read_ring_dimensions(p);
  Scene<3> s = start_scene<3>("ring pressure", p, 1.5e-3, 30e-6);
  const double dx = s.settings.particle_spacing;
  add_material(s, p, "steel");
  const int n_xy = static_cast<int>(std::ceil(d.outer_radius / dx));
  const int n_z = static_cast<int>(std::ceil(d.height / dx));
  std::uint64_t id = 0;
  for (int k = 0; k < n_z; ++k) {
    for (int j = -n_xy; j < n_xy; ++j) {
      for (int i = -n_xy; i < n_xy; ++i) {
        const Vec<3> x((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
        const double r = std::hypot(x[0], x[1]);
        if (r >= d.inner_radius && r < d.outer_radius && x[2] < d.height) {
          add_point(s, x, dx, 0, Role::ring, id++);
        }
      }
    }
  }
  // The bore surface: the innermost lattice layer (r < ri + dx). Its particles share the bore's
  // area 2 pi ri h, so the total force is exact; the force pushes along -n, n = -r_hat (the
  // ring's outward normal at the bore points to the axis).
  Particles<3>& q = s.particles;
  std::vector<std::size_t> surface;
  double radius_sum = 0;
  for (std::size_t a = 0; a < q.n_real; ++a) {
    const double r = std::hypot(q.position[a][0], q.position[a][1]);
    if (r < d.inner_radius + dx) {
      surface.push_back(a);
      radius_sum += r;
    }
  }
  if (surface.empty()) throw InputError("ring pressure: no particle on the bore (dx too large?)");
  // The lattice ring's mass differs from the real ring's (layers of dx do not fill the height,
  // the square lattice not the annulus: -3.3 % for 1:1 at dx = 1.5 mm, +4.7 % for 2:1). The
  // bore load is scaled by the same ratio, so each section's acceleration F / M is the real
  // ring's and the SPH ring can be compared with the FE mesh of the exact ring.
  const double pi = 3.14159265358979323846;
  const double exact_volume =
      pi * (d.outer_radius * d.outer_radius - d.inner_radius * d.inner_radius) * d.height;
  const double mass_ratio = q.n_real * std::pow(dx, 3) / exact_volume;
  const double area = 2.0 * pi * d.inner_radius * d.height * mass_ratio / surface.size();
  for (std::size_t a : surface) {
    const double r = std::hypot(q.position[a][0], q.position[a][1]);
    q.surface_area[a] = area;
    q.surface_normal[a] = Vec<3>(-q.position[a][0] / r, -q.position[a][1] / r, 0.0);
  }
  // The loading (`bore/loading = analytic | table`, shared_materials/bore_pressure.hpp). For the
  // analytic one the bore's initial radius is the surface layer's mean radius, so that V = 1 at
  // t = 0 on average (the layer's particles sit between ri and ri + dx).
  const std::shared_ptr<const BoreLoading> bore =
      make_bore_pressure(Scope(p, "bore"), radius_sum / surface.size(), -d.charge_extension_left);
  // The pressure pushes on each bore section's current circumference over its initial height
  // (the loading has no axial flow of the products): a particle's share of the loaded area
  // grows as r / r0, exactly as the FE model's bore faces (fem/model.cpp, bore_load).
  const double r0 = radius_sum / surface.size();
  s.boundaries.surface_pressure = [bore, r0](double t, const Vec<3>& x) {
    const double r = std::hypot(x[0], x[1]);
    return bore->pressure(t, x[2], r) * (r / r0);
  };
  return s;
}

Scene<2> build_gurney(const Parameters& parameters) {
  const ringfrag::RingDimensions d = read_ring_dimensions(parameters);
  // Line initiation on the axis of the infinitely long cylinder: the centre of the section.
  const Parameters p = with_default_detonation_point(parameters, "0, 0, 0");
  Scene<2> s = start_scene<2>("gurney", p, 0.5e-3, 25e-6);
  const double dx = s.settings.particle_spacing;
  add_material(s, p, "steel");
  add_material(s, p, "explosive");
  const int n = static_cast<int>(std::ceil(d.outer_radius / dx));
  std::uint64_t id = 0;
  for (int j = -n; j < n; ++j) {
    for (int i = -n; i < n; ++i) {
      const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      const double r = x.norm();
      if (r >= d.inner_radius && r < d.outer_radius)
        add_point(s, x, dx, 0, Role::ring, id++);
      else if (r < d.inner_radius)
        add_point(s, x, dx, 1, Role::explosive, id++);
    }
  }
  const double radius = 5.0 * d.outer_radius;
  s.boundaries.domain_lower = Vec<2>(-radius, -radius);
  s.boundaries.domain_upper = Vec<2>(radius, radius);
  return s;
}

namespace {
const bool registered_0 = register_scene<3>("ring", {build_ring, add_bore_pressure_output, true});
const bool registered_1 = register_scene<3>("ring pressure", {build_ring_pressure, nullptr, true});
const bool registered_2 = register_scene<2>("gurney", {build_gurney, nullptr, true});
}  // namespace

}  // namespace ringfrag::sph
