#include "sph/scenes/ring_layout.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "shared_materials/initial_damage.hpp"
#include "sph/scene.hpp"

namespace ringfrag::sph {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Hash streams: layer phases and jitter draw from disjoint keys of uniform_hash(seed, key)
/// (the initial damage hashes the particle id with the steel's own seed).
enum Stream : std::uint64_t { kPhase = 1, kJitter = 2 };
std::uint64_t hash_key(Stream stream, std::uint64_t region, std::uint64_t n) {
  return (static_cast<std::uint64_t>(stream) << 60) ^ (region << 48) ^ n;
}

/// Layers of equal thickness between two faces: their centres and the common thickness.
struct Layers {
  std::vector<double> centre;
  std::vector<double> thickness;
};
void append_layers(Layers& layers, double lower, double upper, double dx) {
  const double length = upper - lower;
  if (!(length > 0)) return;
  const long n = std::max(1L, std::lround(length / dx));
  const double step = length / static_cast<double>(n);
  for (long k = 0; k < n; ++k) {
    layers.centre.push_back(lower + (static_cast<double>(k) + 0.5) * step);
    layers.thickness.push_back(step);
  }
}
Layers axial_layers(const CylinderRegion& region, double dx) {
  Layers layers;
  for (std::size_t i = 0; i + 1 < region.z_faces.size(); ++i) {
    append_layers(layers, region.z_faces[i], region.z_faces[i + 1], dx);
  }
  return layers;
}

template <int dim>
Vec<dim> point(double r, double angle, double z) {
  Vec<dim> x;
  x[0] = r * std::cos(angle);
  x[1] = r * std::sin(angle);
  if constexpr (dim == 3) x[2] = z;
  return x;
}

/// One ring layer at radius r: `annulus_volume` shared by n equal cells, the first at angle
/// 2 pi phase / n. n is the odd number nearest to 2 pi r / dx: a ring of n equally spaced
/// particles maps onto itself under a rotation by 90 (180) degrees whenever 4 (2) divides n,
/// whatever its phase; an odd n leaves no layer any symmetry of the cubic lattice (its mirror
/// axes are at angles set by the hashed phase, almost surely none on x, y or a diagonal).
template <int dim>
void add_ring_layer(const SiteVisitor<dim>& visit, double r, double z, double annulus_volume,
                    double dx, double phase, int radial_layer) {
  const long n = std::max(1L, 2 * std::lround(0.5 * (2.0 * kPi * r / dx - 1.0)) + 1);
  if (n == 1) r = 0;  // a layer of one particle: on the axis
  const double cell_volume = annulus_volume / static_cast<double>(n);
  for (long j = 0; j < n; ++j) {
    const double angle = 2.0 * kPi * (static_cast<double>(j) + phase) / static_cast<double>(n);
    visit({point<dim>(r, angle, z), cell_volume, radial_layer});
  }
}

template <int dim>
void cylindrical_sites(const CylinderRegion& region, double dx, std::uint64_t seed,
                       std::uint64_t region_key, const SiteVisitor<dim>& visit) {
  Layers radial;
  append_layers(radial, region.inner_radius, region.outer_radius, dx);
  Layers axial;
  if constexpr (dim == 3) {
    axial = axial_layers(region, dx);
  } else {
    axial.centre = {0.0};
    axial.thickness = {1.0};  // the 2D cell "volume" is its area
  }
  for (std::size_t l = 0; l < axial.centre.size(); ++l) {
    for (std::size_t k = 0; k < radial.centre.size(); ++k) {
      const double r_in = radial.centre[k] - 0.5 * radial.thickness[k];
      const double r_out = radial.centre[k] + 0.5 * radial.thickness[k];
      const double volume = kPi * (r_out * r_out - r_in * r_in) * axial.thickness[l];
      const double phase = uniform_hash(seed, hash_key(kPhase, region_key, (l << 20) + k));
      add_ring_layer(visit, radial.centre[k], axial.centre[l], volume, dx, phase,
                     static_cast<int>(k));
    }
  }
}

/// The lattice points (i + 1/2) dx (and (k + 1/2) dx in z) inside the region, their layer,
/// no volume yet.
template <int dim, class F>
void lattice_points(const CylinderRegion& region, double dx, F&& visit) {
  const int n_xy = static_cast<int>(std::ceil(region.outer_radius / dx));
  int k_lo = 0, k_hi = 1;
  if constexpr (dim == 3) {
    k_lo = static_cast<int>(std::floor(region.z_faces.front() / dx));
    k_hi = static_cast<int>(std::ceil(region.z_faces.back() / dx));
  }
  for (int k = k_lo; k < k_hi; ++k) {
    const double z = (k + 0.5) * dx;
    if (dim == 3 && !(z >= region.z_faces.front() && z < region.z_faces.back())) continue;
    for (int j = -n_xy; j < n_xy; ++j) {
      for (int i = -n_xy; i < n_xy; ++i) {
        Vec<dim> x;
        x[0] = (i + 0.5) * dx;
        x[1] = (j + 0.5) * dx;
        if constexpr (dim == 3) x[2] = z;
        const double r = std::hypot(x[0], x[1]);
        if (r < region.inner_radius || r >= region.outer_radius) continue;
        const int layer = static_cast<int>(std::floor((r - region.inner_radius) / dx));
        visit(Site<dim>{x, 0.0, layer});
      }
    }
  }
}

/// The lattice points, each with an equal share of the region's exact volume: counted in a
/// first pass, visited in a second.
template <int dim>
void cubic_sites(const CylinderRegion& region, double dx, const SiteVisitor<dim>& visit) {
  std::size_t count = 0;
  lattice_points<dim>(region, dx, [&](const Site<dim>&) { ++count; });
  const double share = region.volume(dim) / static_cast<double>(count);
  lattice_points<dim>(region, dx, [&](Site<dim> site) {
    site.volume = share;
    visit(site);
  });
}

}  // namespace

double CylinderRegion::volume(int dim) const {
  const double area = kPi * (outer_radius * outer_radius - inner_radius * inner_radius);
  return dim == 3 ? area * (z_faces.back() - z_faces.front()) : area;
}

LayoutChoice read_layout(const Parameters& p) {
  if (p.has("lattice jitter") || p.has("lattice jitter seed")) {
    throw InputError(
        "'lattice jitter' and 'lattice jitter seed' are now 'layout jitter' and 'layout seed' "
        "(docs/sph.md, \"Particle layouts\")");
  }
  LayoutChoice c;
  // `layout` (default cylindrical): on the study's cubic lattice the lattice, not the physics,
  // decided where the ring broke: at dx = 1.5 mm 13 of the 15 fragments over 1 g of the 1:1
  // ring had a mirror- or rotation-symmetric partner of the same mass, and its ring was 3.4 %
  // light (issue 13). The ring-conforming layers with hashed phases have no such symmetry and
  // the exact mass; `cubic` (the study's lattice, each point with an equal share of the exact
  // volume) stays for comparison.
  const std::string name = p.get_string("layout", "cylindrical");
  c.layout = select_by_name("layout", name, {"cubic", "cylindrical"}) == 0 ? Layout::cubic
                                                                           : Layout::cylindrical;
  // `layout jitter` (fraction of dx, default 0: the layers need none): each coordinate moved
  // by up to +-jitter dx / 2; a check that no layout pattern remains (Peridigm's fragmenting
  // cylinder jitters its points likewise).
  c.jitter = p.get_double_in("layout jitter", 0.0, 0.0, 0.5);
  // `layout seed` (default 1): the hash seed of the layer phases and of the jitter; another
  // seed gives another layout of the same statistics (for seed scatter).
  const long seed = p.get_integer("layout seed", 1, 0, kMaxExactInteger);
  c.seed = static_cast<std::uint64_t>(seed);
  return c;
}

template <int dim>
void for_each_site(const CylinderRegion& region, const LayoutChoice& choice, double dx,
                   std::uint64_t region_key, const SiteVisitor<dim>& visit) {
  if (dim == 3 && region.z_faces.size() < 2) {
    throw InputError("ring layout: a 3D region needs at least two axial faces");
  }
  const double wall = region.outer_radius - region.inner_radius;
  if (dx > wall) {
    std::ostringstream message;
    message << "the particle spacing dx = " << dx << " m is larger than the ring: a region of "
            << "the scene is " << wall << " m thick radially (outer - inner radius), no particle "
            << "layer fits; give a smaller --dx";
    throw InputError(message.str());
  }
  require_particle_memory(region.volume(dim) / std::pow(dx, dim), dx);
  // Each coordinate of site a moved by up to +-jitter dx / 2, hashed from (a, coordinate).
  std::uint64_t a = 0;
  const double amplitude = choice.jitter * dx;
  const SiteVisitor<dim> jittered = [&](Site<dim> site) {
    for (int d = 0; d < dim && amplitude > 0; ++d) {
      const std::uint64_t n = dim * a + static_cast<std::uint64_t>(d);
      site.position[d] +=
          amplitude * (uniform_hash(choice.seed, hash_key(kJitter, region_key, n)) - 0.5);
    }
    ++a;
    visit(site);
  };
  if (choice.layout == Layout::cubic) {
    cubic_sites<dim>(region, dx, jittered);
  } else {
    cylindrical_sites<dim>(region, dx, choice.seed, region_key, jittered);
  }
}

template void for_each_site<2>(const CylinderRegion&, const LayoutChoice&, double, std::uint64_t,
                               const SiteVisitor<2>&);
template void for_each_site<3>(const CylinderRegion&, const LayoutChoice&, double, std::uint64_t,
                               const SiteVisitor<3>&);

}  // namespace ringfrag::sph
