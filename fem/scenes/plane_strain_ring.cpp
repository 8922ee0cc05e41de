// A one-element-thick ring slice, axial displacement held, under a bore pressure ramped to
// `ramp/pressure` over `ramp/time` (the Lame and plastic-collapse checks).
#include <algorithm>

#include "fem/scenes.hpp"

namespace ringfrag::fem {
namespace {

Scene plane_strain_ring(const Parameters& p) {
  Scene s = start_plane_strain_slice(p, "plane strain ring", 400e-6);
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

const bool registered = register_scene("plane strain ring", plane_strain_ring);

}  // namespace
}  // namespace ringfrag::fem
