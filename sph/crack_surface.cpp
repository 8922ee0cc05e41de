// The crack surface of the bonds (declared and explained in crack_surface.hpp).
#include "sph/crack_surface.hpp"

#include <algorithm>
#include <cmath>

namespace ringfrag::sph {

template <int dim>
void CrackSurface<dim>::rebuild(const Particles<dim>& p,
                                const std::vector<double>& cut_radius_factor) {
  points_.clear();
  cells_.clear();
  max_radius_ = 0;
  double longest_reach = 0;
  for (std::size_t c = 0; c < p.n_real; ++c) {
    const double factor = cut_radius_factor[p.material[c]];
    if (factor <= 0 || !p.history[c].failed) continue;
    const double spacing = std::pow(p.reference_volume[c], 1.0 / dim);
    points_.push_back({p.initial_position[c], factor * spacing});
    max_radius_ = std::max(max_radius_, factor * spacing);
    longest_reach = std::max(longest_reach, 2.0 * p.reference_smoothing_length[c]);
  }
  if (points_.empty()) return;
  cell_size_ = longest_reach + 2.0 * max_radius_;
  for (std::uint32_t k = 0; k < points_.size(); ++k) {
    cells_[key(cell_of(points_[k].place))].push_back(k);
  }
}

template <int dim>
typename CrackSurface<dim>::Cell CrackSurface<dim>::cell_of(const Vec<dim>& x) const {
  return (x / cell_size_).array().floor().template cast<std::int64_t>();
}

template <int dim>
std::uint64_t CrackSurface<dim>::key(const Cell& c) const {
  std::uint64_t k = 1469598103934665603ull;  // FNV-1a over the cell's indices
  for (int i = 0; i < dim; ++i) k = (k ^ static_cast<std::uint64_t>(c[i])) * 1099511628211ull;
  return k;
}

template <int dim>
template <class Visit>
bool CrackSurface<dim>::any_in_box(const Vec<dim>& lower, const Vec<dim>& upper,
                                   Visit&& visit) const {
  const Cell first = cell_of(lower), last = cell_of(upper);
  Cell c = first;
  while (true) {
    const auto found = cells_.find(key(c));
    if (found != cells_.end()) {
      for (const std::uint32_t k : found->second) {
        if (visit(points_[k])) return true;
      }
    }
    int i = 0;  // next cell of the box, odometer order
    while (i < dim && c[i] == last[i]) {
      c[i] = first[i];
      ++i;
    }
    if (i == dim) return false;
    ++c[i];
  }
}

template <int dim>
bool CrackSurface<dim>::near(const Vec<dim>& x, double distance) const {
  if (points_.empty()) return false;
  const double reach = distance + max_radius_;
  const Vec<dim> margin = Vec<dim>::Constant(reach);
  return any_in_box(x - margin, x + margin,
                    [&](const Point& c) { return (c.place - x).squaredNorm() < reach * reach; });
}

template <int dim>
bool CrackSurface<dim>::cuts(const Vec<dim>& xa, const Vec<dim>& xb) const {
  if (points_.empty()) return false;
  const Vec<dim> bond = xb - xa;
  const double length2 = bond.squaredNorm();
  if (!(length2 > 0)) return false;
  const Vec<dim> margin = Vec<dim>::Constant(max_radius_);
  return any_in_box(xa.cwiseMin(xb) - margin, xa.cwiseMax(xb) + margin, [&](const Point& c) {
    const double t = (c.place - xa).dot(bond) / length2;  // where along the bond c projects
    if (!(t > 0 && t < 1)) return false;
    return (xa + t * bond - c.place).squaredNorm() < c.radius * c.radius;
  });
}

template class CrackSurface<1>;
template class CrackSurface<2>;
template class CrackSurface<3>;

}  // namespace ringfrag::sph
