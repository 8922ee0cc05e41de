// Selection by name: every hardening law, damage model and EOS registers itself, from its own
// file, in the registry of its kind, with its parameter declarations and a factory.
//
// A model file ends with a registration object, for example (shared_materials/damage_lemaitre.cpp)
//
//     const Registration<DamageFactory> kRegistration(damage_registry(), "LEf", specs(), factory);
//
// which runs before main (shared_materials is linked whole, so no object file is dropped). Each
// registry is a function-local static (damage_registry() in damage.cpp, ...), so it exists
// before the first registration whatever the order in which the object files are initialised.
// Listings (error messages, --list-parameters, the benchmark) are in byte order of the names,
// which does not depend on that order either. `ringfrag-material --list-parameters` prints the
// registered names and the declared constants of the chosen models.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shared_materials/parameters.hpp"

namespace ringfrag {

/// One registered model: its declared constants (name, default, range, unit, source) and how to
/// build it.
template <class Factory>
struct RegistryEntry {
  std::vector<ParameterSpec> parameters;
  Factory factory;
};

template <class Factory>
class Registry {
 public:
  using Entry = RegistryEntry<Factory>;

  /// Adds model `name`. A second model under a name already taken is a programming error: it
  /// throws std::logic_error (before main, that ends the program with the message).
  void add(const std::string& name, Entry entry) {
    if (name.empty() || !entries_.emplace(name, std::move(entry)).second) {
      throw std::logic_error("model name '" + name + "' registered twice (or empty)");
    }
  }

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }

  /// The entry of `name`. An unknown name raises InputError naming `entry_path` and listing
  /// `also_allowed` (for example "none") followed by the registered names.
  const Entry& at(const std::string& entry_path, const std::string& name,
                  const std::vector<std::string>& also_allowed = {}) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) {
      select_by_name(entry_path, name, names(also_allowed));  // throws, listing the names
      throw InputError("'" + name + "' for parameter '" + entry_path + "' has no model");
    }
    return it->second;
  }

  /// `leading` followed by the registered names in byte order.
  std::vector<std::string> names(std::vector<std::string> leading = {}) const {
    for (const auto& entry : entries_) leading.push_back(entry.first);
    return leading;
  }

 private:
  std::map<std::string, Entry> entries_;
};

/// A factory that constructs `Model` from the factory's arguments, for models whose constructor
/// takes exactly those: Registration<DamageFactory>(..., Construct<LemaitreDamage>()).
template <class Model>
struct Construct {
  template <class... Arguments>
  std::unique_ptr<Model> operator()(Arguments&&... arguments) const {
    return std::make_unique<Model>(std::forward<Arguments>(arguments)...);
  }
};

/// Registers a model when constructed: one namespace-scope object per model file.
template <class Factory>
struct Registration {
  Registration(Registry<Factory>& registry, const std::string& name,
               std::vector<ParameterSpec> parameters, Factory factory) {
    registry.add(name, {std::move(parameters), std::move(factory)});
  }
};

}  // namespace ringfrag
