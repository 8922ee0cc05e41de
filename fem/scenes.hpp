// The FE scenes: the same case files as the SPH solver (`set scene = ...`, default 'ring
// pressure'), FE numerics in `subsection fem`. Each scene registers its builder from its own
// file in fem/scenes/ (ring pressure, plane strain ring, taylor bar):
//
//   const bool registered = register_scene("my scene", build_my_scene);
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "fem/mesh.hpp"
#include "fem/model.hpp"
#include "run_support/ring_dimensions.hpp"
#include "shared_materials/material.hpp"
#include "shared_materials/parameters.hpp"

namespace ringfrag::fem {

struct Scene {
  std::string name;
  MeshData mesh;
  std::unique_ptr<Material> material;
  ModelSettings settings;
  SurfacePressure bore_pressure;
  EndPressure end_pressure;                               ///< none: free end faces
  std::shared_ptr<const RecordedRingLoad> recorded_load;  ///< none: no body load
  /// The ring whose tracer points the run follows (tracers.csv); none for other bodies.
  std::optional<RingDimensions> tracer_ring;
  double tracer_filter_length = 0;  ///< `ring/tracer filter length` [m] (run_support/tracers.hpp)
  Vector3 initial_velocity = Vector3::Zero();
  double element_size = 0;       ///< [m]
  double end_time = 0;           ///< [s]
  double history_interval = 0;   ///< [s]
  double snapshot_interval = 0;  ///< [s]
};

/// Builds the scene of a case (element size `fem/element size`, end time `end time`). Throws
/// InputError for an unknown scene or a bad parameter.
Scene build_scene(const Parameters& parameters);

using SceneBuilder = Scene (*)(const Parameters& parameters);
/// Registers scene `name` (twice is a programming error: the program stops at start-up).
/// Returns true, for a static initialiser.
bool register_scene(const std::string& name, SceneBuilder build);

/// A scene `name` with the case's element size, end time (default `default_end_time` [s]),
/// history and snapshot intervals, FE numerics and steel: what every builder starts from.
Scene start_scene(const Parameters& parameters, const std::string& name, double default_end_time);

/// start_scene with the mesh of a one-element-thick slice of the ring (`ring/...`), every node's
/// axial displacement held: a long ring in plane strain.
Scene start_plane_strain_slice(const Parameters& parameters, const std::string& name,
                               double default_end_time);

}  // namespace ringfrag::fem
