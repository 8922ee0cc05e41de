#include "fem/scenes.hpp"

#include <algorithm>
#include <cmath>

#include "shared_materials/bore_pressure.hpp"
#include "run_support/ring_dimensions.hpp"

namespace ringfrag::fem {
namespace {

ModelSettings read_settings(const Scope& fem) {
  ModelSettings s;
  s.safety_factor = fem.get({"safety factor", s.safety_factor, 0.01, 1, "-",
                             "fraction of the critical step (fem/model.hpp)"});
  s.viscosity_linear = fem.get({"bulk viscosity linear", s.viscosity_linear, 0, 10, "-",
                                "LS-DYNA *CONTROL_BULK_VISCOSITY Q1 default"});
  s.viscosity_quadratic = fem.get({"bulk viscosity quadratic", s.viscosity_quadratic, 0, 10, "-",
                                   "LS-DYNA *CONTROL_BULK_VISCOSITY Q2 default"});
  s.damping = fem.get({"damping", 0.0, 0, 1e9, "1/s", "mass-proportional; quasi-static checks"});
  // The number of failed points (D >= D_c) that erodes an element [-], 1 ... 8: LS-DYNA
  // *MAT_ADD_EROSION NUMFIP (default 1). 8 (all) let elements with failed, strengthless points
  // tangle and erode by inversion instead (3750 of 3750 at h = 1 mm); the default's
  // measurements: docs/fem.md, "Erosion".
  const double failed_points =
      fem.get({"erosion failed points", double(s.erosion_failed_points), 1, kPoints, "-",
               "LS-DYNA *MAT_ADD_EROSION NUMFIP; docs/fem.md, Erosion"});
  if (failed_points != std::floor(failed_points)) {
    throw InputError("parameter 'fem/erosion failed points' must be an integer, got " +
                     fem.get_string("erosion failed points", ""));
  }
  s.erosion_failed_points = static_cast<int>(failed_points);
  return s;
}

Scene start(const Parameters& p, const std::string& name, double element_size, double end_time,
            double default_end_time) {
  Scene s;
  s.name = name;
  const Scope fem(p, "fem");
  s.element_size =
      element_size > 0
          ? element_size
          : fem.get({"element size", 1.5e-3, 1e-5, 1, "m", "edge length of the hexahedra"});
  s.end_time = end_time > 0 ? end_time : p.get_double_in("end time", default_end_time, 1e-12, 1e3);
  s.history_interval = p.get_double_in("history interval", s.end_time / 200, 1e-12, 1e3);
  s.snapshot_interval = p.get_double_in("snapshot interval", s.end_time / 4, 1e-12, 1e3);
  s.settings = read_settings(fem);
  s.material = make_material(Scope(p, "steel"));
  return s;
}

Scene ring_pressure(const Parameters& p, double h, double end_time) {
  Scene s = start(p, "ring pressure", h, end_time, 30e-6);
  const RingDimensions d = read_ring_dimensions(p);
  s.mesh = ring_mesh(d.inner_radius, d.outer_radius, d.height, s.element_size);
  // The ring stands on z = 0 and the initiation point lies `charge extension left` below it,
  // as in the SPH scene. V = (r / r_face0)^2 for each bore face: the ratio of its current to
  // its initial radius, so the faceted bore starts at V = 1 exactly.
  const std::shared_ptr<const BoreLoading> bore =
      make_bore_pressure(Scope(p, "bore"), d.inner_radius, -d.charge_extension_left);
  const double r0 = d.inner_radius;
  s.bore_pressure = [bore, r0](double t, const Vector3& x, const Vector3& x0) {
    const double ratio = std::hypot(x[0], x[1]) / std::hypot(x0[0], x0[1]);
    return bore->pressure(t, x[2], r0 * ratio);
  };
  return s;
}

Scene plane_strain_ring(const Parameters& p, double h, double end_time) {
  Scene s = start(p, "plane strain ring", h, end_time, 400e-6);
  const RingDimensions d = read_ring_dimensions(p);
  s.mesh = ring_mesh(d.inner_radius, d.outer_radius, s.element_size, s.element_size);
  s.settings.plane_strain = true;
  const Scope ramp(p, "ramp");
  const double pressure =
      ramp.get({"pressure", 100e6, 0, 1e11, "Pa", "bore pressure at the end of the ramp"});
  const double time =
      ramp.get({"time", 0.5 * s.end_time, 1e-12, 1e3, "s", "ramp duration; held after"});
  s.bore_pressure = [pressure, time](double t, const Vector3&, const Vector3&) {
    return pressure * std::min(t / time, 1.0);
  };
  return s;
}

Scene taylor_bar(const Parameters& p, double h, double end_time) {
  Scene s = start(p, "taylor bar", h, end_time, 80e-6);
  const Scope bar(p, "taylor bar");
  const char* source = "Johnson & Cook 1983";
  const double length = bar.get({"length", 25.4e-3, 1e-4, 10, "m", source});
  const double diameter = bar.get({"diameter", 7.62e-3, 1e-4, 10, "m", source});
  const double speed = bar.get({"impact velocity", 208, 0, 1e4, "m/s", source});
  s.mesh = bar_mesh(0.5 * diameter, length, s.element_size);
  s.settings.rigid_wall = true;
  s.initial_velocity = Vector3(0, 0, -speed);
  s.bore_pressure = [](double, const Vector3&, const Vector3&) { return 0.0; };
  return s;
}

}  // namespace

Scene build_scene(const Parameters& p, double element_size, double end_time) {
  const std::string name = p.get_string("scene", "ring pressure");
  if (name == "ring") {
    throw InputError(
        "scene 'ring' models the explosive charge, which the FE model does not; "
        "run the ring under the analytic bore loading instead: "
        "cases/ring_*_pressure.prm (scene 'ring pressure')");
  }
  select_by_name("scene", name, {"ring pressure", "plane strain ring", "taylor bar"});
  if (name == "plane strain ring") return plane_strain_ring(p, element_size, end_time);
  if (name == "taylor bar") return taylor_bar(p, element_size, end_time);
  return ring_pressure(p, element_size, end_time);
}

}  // namespace ringfrag::fem
