// Material tracer points that both solvers follow (issue 12 item 4: compare the stress states
// point to point, not only a mid-wall average): at mid-height of the ring, on the bore, at
// mid-wall and on the outer surface, at two angles. A tracer is one filter over the material
// around its target, fixed at t = 0 and the same in both solvers: every material point (an SPH
// ring particle, an FE quadrature point) within 2 l of the target in the reference configuration
// is a member, with the weight m W(|X - X_target| / l) (m its mass, W the cubic spline's shape, l
// `ring/tracer filter length`). Its state at each history time is the members' weighted mean
// (position included), summed in the order of (tracer, member key), so tracers.csv does not
// depend on the rank count. Both solvers then report the same filtered field of the same
// material, whatever their particle spacing or mesh: until 2026-12-24 (session 20) each took its
// one point nearest to the target, and these lay up to 0.8 mm apart at 1.5 mm (an SPH particle,
// smoothed over its own kernel of 2.25 mm, against an FE Gauss point), where the plastic strain
// changes by 0.03 per mm across the wall.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "run_support/ring_dimensions.hpp"

namespace ringfrag {

/// Where a tracer starts [m]: cylindrical (r, theta, z).
struct TracerTarget {
  const char* name;  ///< "bore 0", "mid-wall 0", ... (the angle in degrees)
  double radius, angle, height;
};

constexpr int kTracers = 6;

/// The six targets of a ring: bore, mid-wall, outer surface at theta = 0 and at 37 degrees
/// (an angle no lattice or mesh is symmetric about), all at mid-height. "Bore" and "outer" sit a
/// twelfth of the wall inside the surface, where the first material points are at dx = w / 6.
inline std::array<TracerTarget, kTracers> tracer_targets(const RingDimensions& d) {
  const double w = d.outer_radius - d.inner_radius, z = 0.5 * d.height;
  const double a = d.inner_radius + w / 12, m = d.inner_radius + w / 2, b = d.outer_radius - w / 12;
  const double tilt = 37.0 * 3.14159265358979323846 / 180.0;
  return {{{"bore 0", a, 0, z},
           {"mid-wall 0", m, 0, z},
           {"outer 0", b, 0, z},
           {"bore 37", a, tilt, z},
           {"mid-wall 37", m, tilt, z},
           {"outer 37", b, tilt, z}}};
}

/// The state of one tracer at one instant.
struct TracerState {
  double radius = 0, height = 0;                                ///< current [m]
  double hoop_stress = 0, radial_stress = 0, axial_stress = 0;  ///< [Pa]
  double plastic_strain = 0, temperature = 0, damage = 0;
  /// The fields as an array (for sums over ranks: the owner's values, the others' zeros).
  static constexpr int kFields = 8;
  std::array<double, kFields> fields() const {
    return {radius,       height,         hoop_stress, radial_stress,
            axial_stress, plastic_strain, temperature, damage};
  }
  static TracerState from(const double* f) {
    return {f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7]};
  }
};

inline std::string tracer_header() {
  return "time_s,tracer,radius_m,z_m,hoop_stress_pa,radial_stress_pa,axial_stress_pa,"
         "plastic_strain,temperature_k,damage";
}

/// One row of tracers.csv with its line end.
inline void write_tracer_line(std::ostream& out, double time, const char* name,
                              const TracerState& s) {
  const auto precision = out.precision(9);
  out << time << ',' << name << ',' << s.radius << ',' << s.height << ',' << s.hoop_stress << ','
      << s.radial_stress << ',' << s.axial_stress << ',' << s.plastic_strain << ',' << s.temperature
      << ',' << s.damage << '\n';
  out.precision(precision);
}

/// `ring/tracer filter length` l [m]: the filter's smoothing length (support 2 l). Default 1.5 mm,
/// the default SPH spacing: resolved by the FE mesh and the SPH lattice at the default size and
/// finer, and fixed, so the tracers of runs at different sizes filter the same field.
inline double read_tracer_filter_length(const Parameters& p) {
  return Scope(p, "ring").get({"tracer filter length", 1.5e-3, 1e-5, 0.1, "m",
                               "RingFrag choice: the default SPH dx (docs/fem_replay_check.md)"});
}

/// The filter's shape at `distance` [m] for length l: the cubic spline of Monaghan & Lattanzio
/// (1985) without its normalisation (which the weighted mean divides out); 0 from 2 l on.
inline double tracer_filter_weight(double distance, double l) {
  const double q = distance / l;
  if (q >= 2) return 0;
  if (q >= 1) return 0.25 * (2 - q) * (2 - q) * (2 - q);
  return 1 - 1.5 * q * q + 0.75 * q * q * q;
}

/// One material point's weighted state in one tracer, as a solver's rank hands it on.
struct TracerRecord {
  std::int32_t tracer = 0;  ///< index into tracer_targets()
  std::uint64_t key = 0;    ///< the solver's material point (SPH particle id, FE 8 cell + point)
  double weight = 0;        ///< m W [kg]
  std::array<double, TracerState::kFields> fields{};  ///< the point's own TracerState::fields()
};

/// The tracers' states from all members' records (those of every rank): the weighted means,
/// summed in (tracer, key) order. A tracer with no member left (all failed, eroded) reads 0.
inline std::array<TracerState, kTracers> average_tracer_records(std::vector<TracerRecord> records) {
  std::sort(records.begin(), records.end(), [](const TracerRecord& a, const TracerRecord& b) {
    return std::tie(a.tracer, a.key) < std::tie(b.tracer, b.key);
  });
  std::array<double, kTracers> weight{};
  std::array<std::array<double, TracerState::kFields>, kTracers> sum{};
  for (const TracerRecord& r : records) {
    weight[r.tracer] += r.weight;
    for (int k = 0; k < TracerState::kFields; ++k) sum[r.tracer][k] += r.weight * r.fields[k];
  }
  std::array<TracerState, kTracers> states{};
  for (int t = 0; t < kTracers; ++t) {
    if (weight[t] <= 0) continue;
    for (double& v : sum[t]) v /= weight[t];
    states[t] = TracerState::from(sum[t].data());
  }
  return states;
}

/// The distance of (x, y, z) [m] to a target.
inline double distance_to(const TracerTarget& t, double x, double y, double z) {
  return std::hypot(x - t.radius * std::cos(t.angle), y - t.radius * std::sin(t.angle),
                    z - t.height);
}

}  // namespace ringfrag
