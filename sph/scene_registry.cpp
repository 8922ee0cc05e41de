#include "sph/scene_registry.hpp"

#include <algorithm>
#include <iostream>

namespace ringfrag::sph {
namespace {

bool registered_in_any_dimension(const std::string& name) {
  return scene_types<1>().count(name) + scene_types<2>().count(name) +
             scene_types<3>().count(name) >
         0;
}

}  // namespace

template <int dim>
bool register_scene(const std::string& name, SceneType<dim> type) {
  if (registered_in_any_dimension(name) || type.build == nullptr) {
    std::cerr << "ringfrag-sph: scene '" << name << "' registered twice or without a builder\n";
    std::abort();
  }
  scene_types<dim>().emplace(name, type);
  return true;
}

template bool register_scene<1>(const std::string&, SceneType<1>);
template bool register_scene<2>(const std::string&, SceneType<2>);
template bool register_scene<3>(const std::string&, SceneType<3>);

std::vector<std::string> scene_names() {
  std::vector<std::string> names;
  for (const auto& [name, type] : scene_types<1>()) names.push_back(name);
  for (const auto& [name, type] : scene_types<2>()) names.push_back(name);
  for (const auto& [name, type] : scene_types<3>()) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

int scene_dimension(const std::string& name) {
  if (scene_types<1>().count(name)) return 1;
  if (scene_types<2>().count(name)) return 2;
  if (scene_types<3>().count(name)) return 3;
  select_by_name("scene", name, scene_names());  // throws, listing the registered scenes
  return 0;
}

}  // namespace ringfrag::sph

namespace ringfrag::sph {

template <int dim>
Scene<dim> build_scene(const Parameters& parameters, const ParticleFilter<dim>& keep) {
  const std::string name = parameters.get_string("scene");
  if (scene_dimension(name) != dim) {
    throw InputError("scene '" + name + "' is not a " + std::to_string(dim) + "D scene");
  }
  return scene_type<dim>(name).build(parameters, keep);
}

template Scene<1> build_scene<1>(const Parameters&, const ParticleFilter<1>&);
template Scene<2> build_scene<2>(const Parameters&, const ParticleFilter<2>&);
template Scene<3> build_scene<3>(const Parameters&, const ParticleFilter<3>&);

}  // namespace ringfrag::sph
