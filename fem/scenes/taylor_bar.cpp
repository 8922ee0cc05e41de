// The 4340 cylinder on a rigid wall (Johnson & Cook 1983).
#include "fem/scenes.hpp"

namespace ringfrag::fem {
namespace {

Scene taylor_bar(const Parameters& p) {
  Scene s = start_scene(p, "taylor bar", 80e-6);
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

const bool registered = register_scene("taylor bar", taylor_bar);

}  // namespace
}  // namespace ringfrag::fem
