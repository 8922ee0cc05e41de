// The SPH scenes, each registered from its own file (`set scene = NAME` in the case file):
//
//   namespace {
//   Scene<3> build_my_scene(const Parameters& p, const ParticleFilter<3>&) { ... }
//   const bool registered = register_scene<3>("my scene", {build_my_scene});
//   }
//
// An entry says what the scene is made of (its builder and dimension) and what it writes beyond
// the common outputs of sph/outputs.hpp (`add_outputs`), and whether the run ends with the ring
// plots (compare/plot_ring.py). `ringfrag-sph --list-scenes` lists the registered scenes.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sph/output.hpp"
#include "sph/scene.hpp"

namespace ringfrag::sph {

template <int dim>
struct SceneType {
  /// Builds the scene from the case file; a builder may build only the particles `keep` keeps
  /// (and then sets Scene::filtered).
  Scene<dim> (*build)(const Parameters& parameters, const ParticleFilter<dim>& keep) = nullptr;
  /// Appends the scene's own outputs (null: the common ones only).
  void (*add_outputs)(OutputList<dim>& outputs, const OutputContext<dim>& context) = nullptr;
  /// The run ends with compare/plot_ring.py on its output directory (ring.png).
  bool ring_plots = false;
};

/// The registered scenes of one dimension, by name.
template <int dim>
std::map<std::string, SceneType<dim>>& scene_types() {
  static std::map<std::string, SceneType<dim>> types;
  return types;
}

/// Registers scene `name`; a second scene of the same name (in any dimension) is a programming
/// error and stops the program at start-up. Returns true, for a static initialiser.
template <int dim>
bool register_scene(const std::string& name, SceneType<dim> type);

/// The names of all registered scenes, sorted.
std::vector<std::string> scene_names();

/// The dimension of scene `name`; InputError listing the registered scenes if there is none.
int scene_dimension(const std::string& name);

/// The registered scene `name` of dimension `dim` (scene_dimension(name) must be dim).
template <int dim>
const SceneType<dim>& scene_type(const std::string& name) {
  return scene_types<dim>().at(name);
}

}  // namespace ringfrag::sph
