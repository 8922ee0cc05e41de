// The SPH run's outputs (run_support/output.hpp for the calls they receive): every run has the
// common outputs of sph/outputs.hpp (history, first failure, fragments, snapshots); a scene adds
// its own (sph/scene_registry.hpp: the ring's bore pressure, the Taylor bar's final dimensions,
// the 1D profile). At every snapshot the driver finds the ring's fragments once and gives them to
// every output.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "run_support/output.hpp"
#include "shared_materials/parameters.hpp"
#include "sph/fragments.hpp"
#include "sph/parallel/ranks.hpp"
#include "sph/simulation.hpp"

namespace ringfrag::sph {

/// What an output is built from.
template <int dim>
struct OutputContext {
  const Parameters& parameters;
  const Simulation<dim>& simulation;  ///< built and initialised, before a restart's state
  const Ranks& ranks;
  std::filesystem::path directory;  ///< the run's output directory
  double particle_spacing;          ///< dx of the scene [m]
};

template <int dim>
using Output = ringfrag::Output<Simulation<dim>, FragmentList<dim>>;

template <int dim>
using OutputList = std::vector<std::unique_ptr<Output<dim>>>;

}  // namespace ringfrag::sph
