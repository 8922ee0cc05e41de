#include "sph/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sph/parallel/ranks.hpp"

namespace ringfrag::sph {
namespace {

/// Radial unit vector and radius of x (in the x-y plane; along x in 1D).
template <int dim>
double radial(const Vec<dim>& x, Vec<dim>& unit) {
  unit.setZero();
  if (dim == 1) {
    unit[0] = x[0] >= 0 ? 1.0 : -1.0;
    return std::fabs(x[0]);
  }
  const double r = std::hypot(x[0], x[1]);
  if (r > 0) {
    unit[0] = x[0] / r;
    unit[1] = x[1] / r;
  }
  return r;
}

/// sigma_theta_theta = t . sigma . t with t the hoop direction (-sin, cos, 0).
template <int dim>
double hoop_stress(const Vec<dim>& unit, const Tensor3& stress) {
  if (dim == 1) return stress(1, 1);
  const Vector3 t(-unit[1], unit[0], 0.0);
  return t.dot(stress * t);
}

}  // namespace

std::string history_header() { return ring_history_header() + ",max_pressure_pa,max_pressure_x_m"; }

std::string history_line(const HistoryRow& r) {
  std::ostringstream out;
  out.precision(9);
  write_ring_history(out, r.ring);
  out << ',' << r.max_pressure << ',' << r.max_pressure_position;
  return out.str();
}

template <int dim>
HistoryRow measure(const Simulation<dim>& simulation) {
  const Particles<dim>& p = simulation.particles();
  HistoryRow row;
  row.ring.time = simulation.time();
  double ring_mass = 0, failed_mass = 0, radius_sum = 0, velocity_sum = 0;
  double r_min = INFINITY, r_max = 0;
  // The largest pressure and, among particles that share it (a symmetric lattice), the one of
  // smallest global id: the same particle on any number of ranks.
  std::uint64_t max_pressure_id = UINT64_MAX;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (!p.active[a]) continue;
    if (p.pressure[a] > row.max_pressure ||
        (p.pressure[a] == row.max_pressure && p.pressure[a] > 0 && p.id[a] < max_pressure_id)) {
      row.max_pressure = p.pressure[a];
      row.max_pressure_position = p.position[a][0];
      max_pressure_id = p.id[a];
    }
    if (p.role[a] != Role::ring) continue;
    Vec<dim> unit;
    const double r = radial<dim>(p.position[a], unit);
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
    ring_mass += p.mass[a];
    radius_sum += p.mass[a] * r;
    velocity_sum += p.mass[a] * p.velocity[a].dot(unit);
    row.ring.max_damage = std::max(row.ring.max_damage, p.history[a].damage);
    if (p.history[a].failed) failed_mass += p.mass[a];
  }
  // Over the ranks of a distributed run (identities on one rank).
  const Ranks& ranks = Ranks::world();
  const EnergyBalance e = simulation.energy();
  double sums[8] = {ring_mass, failed_mass, radius_sum, velocity_sum,
                    e.kinetic, e.internal,  e.removed,  e.external_work};
  ranks.sum(sums, 8);
  ring_mass = sums[0], failed_mass = sums[1], radius_sum = sums[2], velocity_sum = sums[3];
  double maxima[4] = {row.ring.max_damage, row.max_pressure, r_max, -r_min};
  const double local_max_pressure = row.max_pressure;
  ranks.max(maxima, 4);
  row.ring.max_damage = maxima[0], row.max_pressure = maxima[1], r_max = maxima[2];
  r_min = -maxima[3];
  if (ranks.distributed()) {  // the position of the largest pressure: the smallest id's
    const bool has_max = local_max_pressure == row.max_pressure && row.max_pressure > 0;
    const double id = ranks.min(has_max ? static_cast<double>(max_pressure_id) : INFINITY);
    double x = has_max && static_cast<double>(max_pressure_id) == id ? row.max_pressure_position
                                                                     : INFINITY;
    x = ranks.min(x);
    row.max_pressure_position = std::isfinite(x) ? x : 0.0;
  }
  if (ring_mass > 0) {
    row.ring.mean_radius = radius_sum / ring_mass;
    row.ring.mean_radial_velocity = velocity_sum / ring_mass;
    row.ring.failed_mass_fraction = failed_mass / ring_mass;
    double hoop = 0, count = 0;
    const MidWallBand band(row.ring.mean_radius, r_min, r_max);
    for (std::size_t a = 0; a < p.n_real; ++a) {
      if (!p.active[a] || p.role[a] != Role::ring) continue;
      Vec<dim> unit;
      const double r = radial<dim>(p.position[a], unit);
      if (!band.contains(r)) continue;
      hoop += hoop_stress<dim>(unit, p.stress[a]);
      count += 1;
    }
    double band_sums[2] = {hoop, count};
    ranks.sum(band_sums, 2);
    row.ring.hoop_stress_mid = band_sums[1] > 0 ? band_sums[0] / band_sums[1] : 0.0;
  }
  const EnergyBalance total{sums[4], sums[5], sums[6], sums[7]};
  row.ring.kinetic_energy = total.kinetic;
  row.ring.internal_energy = total.internal;
  row.ring.total_energy = total.total();
  return row;
}

int clamped_bin(double x, double lower, double width, int count) {
  const double k = std::floor((x - lower) / width);
  return static_cast<int>(std::clamp(k, 0.0, count - 1.0));
}

BoreBins bore_bins(const Particles<3>& p, double dx) {
  double z_min = INFINITY, z_max = -INFINITY;
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (p.role[a] != Role::ring) continue;
    z_min = std::min(z_min, p.position[a][2]);
    z_max = std::max(z_max, p.position[a][2]);
  }
  z_min = Ranks::world().min(z_min);
  z_max = Ranks::world().max(z_max);
  BoreBins bins;
  if (!(z_max >= z_min)) return bins;  // no ring: no bins
  const double extent = z_max - z_min + dx;
  bins.count = std::max(1, static_cast<int>(std::lround(extent / dx)));
  bins.z_lower = z_min - 0.5 * dx;
  bins.width = extent / bins.count;
  bins.initial_bore_radius = bore_radius_profile(p, bins);
  return bins;
}

std::vector<double> bore_radius_profile(const Particles<3>& p, const BoreBins& bins) {
  std::vector<double> bore_radius(bins.count, INFINITY);
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (!p.active[a] || p.role[a] != Role::ring) continue;
    const int k = bins.clamped_bin(p.position[a][2]);
    bore_radius[k] = std::min(bore_radius[k], std::hypot(p.position[a][0], p.position[a][1]));
  }
  Ranks::world().min(bore_radius.data(), bins.count);
  return bore_radius;
}

std::vector<double> bore_load_profile(const Particles<3>& p, const std::vector<Vec<3>>& force,
                                      const BoreBins& bins, double inner_radius) {
  std::vector<double> radial_force(bins.count, 0.0);
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (!p.active[a] || p.role[a] != Role::ring) continue;
    const double r = std::hypot(p.position[a][0], p.position[a][1]);
    radial_force[bins.clamped_bin(p.position[a][2])] +=
        (force[a][0] * p.position[a][0] + force[a][1] * p.position[a][1]) / r;
  }
  Ranks::world().sum(radial_force.data(), bins.count);
  const std::vector<double> bore_radius = bore_radius_profile(p, bins);
  std::vector<double> pressure(bins.count, 0.0);
  for (int k = 0; k < bins.count; ++k) {
    const double stretch = bore_radius[k] / bins.initial_bore_radius[k];
    const double area = 2.0 * 3.14159265358979323846 * inner_radius * bins.width * stretch;
    pressure[k] = std::isfinite(stretch) && area > 0 ? radial_force[k] / area : 0.0;
  }
  return pressure;
}

EndBins end_bins(const BoreBins& bore, double inner_radius, double outer_radius, double dx) {
  EndBins bins;
  bins.r_lower = 0.5 * inner_radius;
  bins.width = dx;
  bins.count = std::max(1, static_cast<int>(std::ceil((4 * outer_radius - bins.r_lower) / dx)));
  bins.z_middle = bore.z_lower + 0.5 * bore.count * bore.width;
  return bins;
}

std::array<std::vector<double>, 2> end_load_profiles(const Particles<3>& p,
                                                     const std::vector<Vec<3>>& force,
                                                     const EndBins& bins) {
  std::vector<double> sums(2 * bins.count, 0.0);  // lower end's bins, then the upper end's
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (!p.active[a] || p.role[a] != Role::ring) continue;
    const int k = bins.clamped_bin(std::hypot(p.position[a][0], p.position[a][1]));
    const bool upper = p.position[a][2] >= bins.z_middle;
    sums[(upper ? bins.count : 0) + k] += upper ? -force[a][2] : force[a][2];
  }
  Ranks::world().sum(sums.data(), 2 * bins.count);
  std::array<std::vector<double>, 2> pressure{std::vector<double>(bins.count),
                                              std::vector<double>(bins.count)};
  for (int end = 0; end < 2; ++end) {
    for (int k = 0; k < bins.count; ++k) {
      const double area = 2.0 * 3.14159265358979323846 * bins.centre(k) * bins.width;
      pressure[end][k] = sums[end * bins.count + k] / area;
    }
  }
  return pressure;
}

int SectionCells::cell(const Vec<3>& x0) const {
  const int i = clamped_bin(std::hypot(x0[0], x0[1]), r_lower, r_width, n_r);
  return i * n_z + clamped_bin(x0[2], z_lower, z_width, n_z);
}

SectionCells section_cells(double inner_radius, double outer_radius, double height, double dx) {
  SectionCells cells;
  cells.n_r = std::max(1, static_cast<int>(std::lround((outer_radius - inner_radius) / dx)));
  cells.n_z = std::max(1, static_cast<int>(std::lround(height / dx)));
  cells.r_lower = inner_radius;
  cells.r_width = (outer_radius - inner_radius) / cells.n_r;
  cells.z_width = height / cells.n_z;
  return cells;
}

std::vector<double> ring_load_profile(const Particles<3>& p, const std::vector<Vec<3>>& force,
                                      const SectionCells& cells) {
  const int n = cells.count();
  std::vector<double> sums(3 * n, 0.0);  // radial force, axial force, mass per cell
  for (std::size_t a = 0; a < p.n_real; ++a) {
    if (!p.active[a] || p.role[a] != Role::ring) continue;
    const int c = cells.cell(p.initial_position[a]);
    const double r = std::hypot(p.position[a][0], p.position[a][1]);
    sums[3 * c] += (force[a][0] * p.position[a][0] + force[a][1] * p.position[a][1]) / r;
    sums[3 * c + 1] += force[a][2];
    sums[3 * c + 2] += p.mass[a];
  }
  Ranks::world().sum(sums.data(), 3 * n);
  std::vector<double> load(2 * n, 0.0);
  for (int c = 0; c < n; ++c) {
    if (!(sums[3 * c + 2] > 0)) continue;
    load[2 * c] = sums[3 * c] / sums[3 * c + 2];
    load[2 * c + 1] = sums[3 * c + 1] / sums[3 * c + 2];
  }
  return load;
}

std::string pressure_table_header(const std::string& coordinate) {
  return "time_s," + coordinate + ",pressure_pa";
}

std::string pressure_table_lines(double time, const std::vector<double>& coordinate,
                                 const std::vector<double>& pressure) {
  std::ostringstream out;
  out.precision(10);
  for (std::size_t k = 0; k < coordinate.size(); ++k) {
    out << time << ',' << coordinate[k] << ',' << pressure[k] << '\n';
  }
  return out.str();
}

template HistoryRow measure(const Simulation<1>&);
template HistoryRow measure(const Simulation<2>&);
template HistoryRow measure(const Simulation<3>&);

}  // namespace ringfrag::sph
