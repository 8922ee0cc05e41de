// Scenes: what a case file describes (geometry, materials, loading, numerics), built into
// particles and a Simulation. Each scene's builder registers itself in its own file under the
// name the case file selects with `set scene = NAME` (sph/scene_registry.hpp); the helpers
// below are shared by the builders.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shared_materials/parameters.hpp"
#include "sph/simulation.hpp"

namespace ringfrag::sph {

/// Which particles a builder adds on this rank of a distributed run: keep(x, id) for the particle
/// of global id `id` at x; empty keeps all (docs/sph.md, "Distributed runs": Building the scene).
template <int dim>
using ParticleFilter = std::function<bool(const Vec<dim>& position, std::uint64_t id)>;

template <int dim>
struct Scene {
  std::string name;
  Particles<dim> particles;
  /// The builder honoured its ParticleFilter: `particles` are the kept ones only, with the ids
  /// the whole scene gives them. False: the whole scene, whatever the filter.
  bool filtered = false;
  std::vector<std::unique_ptr<Material>> materials;
  std::vector<MaterialNumerics> numerics;
  Boundaries<dim> boundaries;
  SimulationSettings settings;
  double end_time = 0;  ///< [s]
};

/// Builds the scene the case file names (`scene`), which must be a `dim`-dimensional one; its
/// particle spacing is the case's `dx` (the command line's --dx sets that entry).
template <int dim>
Scene<dim> build_scene(const Parameters& parameters, const ParticleFilter<dim>& keep = {});

// Helpers shared by the builders ------------------------------------------------------------

/// Material `name` of the case file and its SPH numerics (`name/sph/...`).
struct MaterialEntry {
  std::unique_ptr<Material> material;
  MaterialNumerics numerics;
};
MaterialEntry read_material(const Parameters& parameters, const std::string& name);

/// Sets `path` to `value` in a copy of the case unless the case file sets it: a scene's own
/// defaults for its material (the library's defaults are those of the ring's 4340 steel).
void set_default(Parameters& parameters, const std::string& path, const std::string& value);
/// `value` with 17 significant digits (a default set with set_default reads back exactly).
std::string exact_number(double value);

/// An isotropic linear elastic solid (no yield, no damage) from the shared library, as the
/// elastic scenes of Gray, Monaghan & Swift 2001 use it.
struct ElasticSolid {
  double youngs_modulus, poisson_ratio, density;  ///< [Pa], [-], [kg/m^3]
  double bulk_sound_speed;                        ///< c0 = sqrt(K / rho0) of (E, nu) [m/s]
};
/// Defaults of material `name` unless the case sets them: hardening "elastic", damage "none",
/// EOS Mie-Gruneisen with S1 = 0 and gamma0 = 0 (p = K mu / (1 + mu) in compression, K mu in
/// tension, mu = rho / rho0 - 1: p = c0^2 (rho - rho0) to first order), E, nu, rho0 as given
/// and c0 = sqrt(K / rho0), K = E / (3 (1 - 2 nu)), so that bulk and shear moduli are those of
/// (E, nu). A c0 given in the case that disagrees with (E, nu) by more than 0.1 % is kept with
/// a warning naming `scene`. Returns E, nu, rho0 of the case and c0 of (E, nu).
ElasticSolid elastic_solid_defaults(Parameters& parameters, const std::string& name,
                                    const std::string& scene, double youngs_modulus,
                                    double poisson_ratio, double density);

/// Common settings: kernel, CFL, smoothing, spacing.
SimulationSettings read_settings(const Parameters& parameters, double spacing);
double read_spacing(const Parameters& parameters, double fallback);
/// Refuses (InputError) a scene of about `count` particles at spacing `dx` [m] that cannot fit
/// the memory budget (run_support/memory_budget.hpp); called by the builders before they
/// allocate their particles.
void require_particle_memory(double count, double dx);

/// A scene `name` with the case's particle spacing `dx` (default `default_dx`), numerics and
/// `end time` (default `default_end_time`).
template <int dim>
Scene<dim> start_scene(const std::string& name, const Parameters& parameters, double default_dx,
                       double default_end_time) {
  Scene<dim> s;
  s.name = name;
  s.settings = read_settings(parameters, read_spacing(parameters, default_dx));
  s.end_time = parameters.get_double_in("end time", default_end_time, 1e-12, 1e3);
  return s;
}

/// Appends material `name` of the case, with its SPH numerics, to the scene.
template <int dim>
void add_material(Scene<dim>& scene, const Parameters& parameters, const std::string& name) {
  MaterialEntry e = read_material(parameters, name);
  scene.materials.push_back(std::move(e.material));
  scene.numerics.push_back(e.numerics);
}

}  // namespace ringfrag::sph
