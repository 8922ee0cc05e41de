#include "fem/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "run_support/memory_budget.hpp"
#include "shared_materials/parameters.hpp"

namespace ringfrag::fem {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Builds structured blocks into one mesh, merging vertices that coincide (to 1 nm), so
/// blocks that touch (and the ring's seam at theta = 0 = 2 pi) share their nodes.
class BlockMesher {
 public:
  /// Adds the image of [0, 1]^3 under `map`, with n[d] cells along parameter d.
  template <class Map>
  void add_block(const Map& map, std::array<int, 3> n) {
    for (int k = 0; k < n[2]; ++k) {
      for (int j = 0; j < n[1]; ++j) {
        for (int i = 0; i < n[0]; ++i) {
          std::array<unsigned, 8> cell;
          for (int v = 0; v < 8; ++v) {
            const double u = double(i + (v & 1)) / n[0];
            const double w = double(j + ((v >> 1) & 1)) / n[1];
            const double s = double(k + ((v >> 2) & 1)) / n[2];
            cell[v] = vertex(map(u, w, s));
          }
          mesh_.cells.push_back(oriented(cell));
        }
      }
    }
  }
  MeshData take() { return std::move(mesh_); }

 private:
  unsigned vertex(const Vector3& x) {
    const auto key = std::make_tuple(std::llround(x[0] * 1e9), std::llround(x[1] * 1e9),
                                     std::llround(x[2] * 1e9));
    const auto found = index_.find(key);
    if (found != index_.end()) return found->second;
    mesh_.vertices.push_back(x);
    const unsigned id = static_cast<unsigned>(mesh_.vertices.size() - 1);
    index_.emplace(key, id);
    return id;
  }
  /// deal.II needs a positive Jacobian: mirror the cell in its first direction if it is not.
  std::array<unsigned, 8> oriented(std::array<unsigned, 8> cell) const {
    const auto& x = mesh_.vertices;
    const Vector3 a = x[cell[1]] - x[cell[0]], b = x[cell[2]] - x[cell[0]],
                  c = x[cell[4]] - x[cell[0]];
    if (a.cross(b).dot(c) < 0) {
      for (int v = 0; v < 8; v += 2) std::swap(cell[v], cell[v + 1]);
    }
    return cell;
  }

  MeshData mesh_;
  std::map<std::tuple<long long, long long, long long>, unsigned> index_;
};

/// Refuses (InputError) a mesh of about `volume` / h^3 elements that cannot fit the memory budget
/// (run_support/memory_budget.hpp), before the vertex and cell lists are allocated.
void require_element_memory(double volume, double h) {
  // Peak resident memory of the 1:1 ring: 265 MB at 15,000 elements, 863 MB at 108,000
  // (6.4 kB per added element, one rank): 6 kB is the estimate.
  constexpr double kBytesPerElement = 6000;
  std::ostringstream remedy;
  remedy << "increase the element size h = " << h << " m (--h)";
  require_memory(volume / (h * h * h), kBytesPerElement, "elements", remedy.str());
}

int cells_along(double extent, double size, int at_least) {
  return std::max(at_least, static_cast<int>(std::lround(extent / size)));
}

}  // namespace

MeshData ring_mesh(double ri, double ro, double height, double h, int elements_around) {
  if (h > ro - ri) {
    std::ostringstream message;
    message << "the element size h = " << h << " m is larger than the ring's wall (outer - inner "
            << "radius = " << ro - ri << " m): give a smaller --h";
    throw InputError(message.str());
  }
  require_element_memory(kPi * (ro * ro - ri * ri) * std::max(height, h), h);
  const int n_r = cells_along(ro - ri, h, 1);
  const int n_theta = elements_around > 0 ? elements_around : cells_along(kPi * (ri + ro), h, 12);
  const int n_z = cells_along(height, h, 1);
  BlockMesher mesher;
  // Parameters (theta, r, z): cells are ordered by angle first (sectors per rank).
  mesher.add_block(
      [&](double a, double b, double c) {
        const double r = ri + b * (ro - ri), theta = 2 * kPi * a;
        return Vector3(r * std::cos(theta), r * std::sin(theta), c * height);
      },
      {n_theta, n_r, n_z});
  MeshData mesh = mesher.take();
  const double tolerance = 0.25 * (ro - ri) / n_r;
  mesh.boundary_of = [=](const Vector3& x) {
    if (x[2] < 1e-3 * height) return kBottom;
    if (x[2] > (1 - 1e-3) * height) return kTop;
    const double r = std::hypot(x[0], x[1]);
    if (r < ri + tolerance) return kBore;
    if (r > ro - tolerance) return kOuter;
    return kOtherSurface;
  };
  return mesh;
}

MeshData bar_mesh(double radius, double length, double h) {
  require_element_memory(kPi * radius * radius * length, h);
  const double a = 0.5 * radius;  // half side of the square core
  const int n = cells_along(2 * a, h, 2);
  const int m = cells_along(0.4 * radius, h, 1);
  const int n_z = cells_along(length, h, 1);
  BlockMesher mesher;
  mesher.add_block([&](double u, double v,
                       double w) { return Vector3(a * (2 * u - 1), a * (2 * v - 1), w * length); },
                   {n, n, n_z});
  for (int side = 0; side < 4; ++side) {
    const double angle = side * 0.5 * kPi;
    const double c = std::cos(angle), s = std::sin(angle);
    mesher.add_block(
        [&](double u, double v, double w) {
          const double t = 2 * u - 1;  // along the square's edge
          const double inner_x = a, inner_y = t * a;
          const double theta = t * 0.25 * kPi;
          const double x = (1 - v) * inner_x + v * radius * std::cos(theta);
          const double y = (1 - v) * inner_y + v * radius * std::sin(theta);
          return Vector3(c * x - s * y, s * x + c * y, w * length);
        },
        {n, m, n_z});
  }
  MeshData mesh = mesher.take();
  mesh.boundary_of = [=](const Vector3& x) {
    if (x[2] < 1e-3 * length) return kBottom;
    if (x[2] > (1 - 1e-3) * length) return kTop;
    return kOtherSurface;
  };
  return mesh;
}

}  // namespace ringfrag::fem
