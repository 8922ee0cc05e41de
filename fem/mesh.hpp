// Hexahedral meshes of the FE scenes, as vertex and cell lists (the coarse mesh of the
// parallel::distributed::Triangulation; no refinement, so cell i of the list is coarse cell i
// on every rank and seeds by it are rank-independent).
#pragma once

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <functional>
#include <vector>

#include "shared_materials/tensor.hpp"

namespace ringfrag::fem {

/// Boundary ids of the faces.
enum Boundary : unsigned char { kBore = 0, kOuter = 1, kBottom = 2, kTop = 3, kOtherSurface = 4 };

struct MeshData {
  std::vector<Vector3> vertices;               ///< [m]
  std::vector<std::array<unsigned, 8>> cells;  ///< deal.II lexicographic vertex order
  std::function<Boundary(const Vector3& face_centre)> boundary_of;
};

/// Ring (annulus) ri <= r <= ro, 0 <= z <= height, with about `element_size` edges: n_r =
/// round((ro - ri) / h), n_theta = round(2 pi r_mid / h) (at least 12), n_z = round(height / h)
/// (at least 1). The cells are ordered by angle first, so a partition is a set of sectors.
/// `elements_around` > 0 sets the number of elements around the ring (elements longer in the
/// hoop direction: for axisymmetric loads, where nothing varies around); 0: about the mean
/// circumference over element_size.
MeshData ring_mesh(double inner_radius, double outer_radius, double height, double element_size,
                   int elements_around = 0);

/// Solid cylinder of radius R along z, 0 <= z <= length (the Taylor bar): an O-grid, a square
/// core of side R (n_core cells a side) and 4 blocks to the circle, n_z layers.
MeshData bar_mesh(double radius, double length, double element_size);

}  // namespace ringfrag::fem
