// A large-deformation check owned by neither solver (issue 12, item 2): the plane-strain slice
// of a thick tube whose bore is driven radially outwards at a slow constant speed, so that the
// wall flows plastically through a large expansion while the pressure its bore needs is
// measured (the drive's reaction, history.csv's bore_pressure_pa). For a rigid-perfectly-
// plastic incompressible von Mises tube in plane strain the quasi-static pressure is
//     p = (2 / sqrt 3) sigma_y ln(b / a)
// with the *current* radii, tied by volume conservation: b^2 - a^2 = b0^2 - a0^2 (Hill 1950,
// ch. V). tests/fem/check_expanding_tube.py compares the two up to a bore strain of 100 %.
#include "fem/scenes.hpp"

namespace ringfrag::fem {
namespace {

Scene expanding_tube(const Parameters& p) {
  Scene s = start_plane_strain_slice(p, "expanding tube", 1000e-6);
  const Scope tube(p, "tube");
  // 20 m/s keeps the wall's inertia below 1 % of the pressure (rho v^2 / r ~ 0.2 MPa m over a
  // 10 mm wall against 140-410 MPa) and the run short (the bore doubles in about 950 us).
  s.settings.bore_speed =
      tube.get({"bore speed", 20, 1e-3, 1e3, "m/s", "radial speed of the driven bore (chosen)"});
  s.settings.bore_speed_ramp = tube.get(
      {"ramp time", 20e-6, 0, 1, "s", "the speed is reached linearly over this time (chosen)"});
  s.bore_pressure = [](double, const Vector3&, const Vector3&) { return 0.0; };
  return s;
}

const bool registered = register_scene("expanding tube", expanding_tube);

}  // namespace
}  // namespace ringfrag::fem
