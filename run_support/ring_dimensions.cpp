#include "run_support/ring_dimensions.hpp"

namespace ringfrag {

RingDimensions read_ring_dimensions(const Parameters& p) {
  const char* source = "REFERENCE.md section 1";
  const Scope ring(p, "ring");
  RingDimensions g;
  g.inner_radius = ring.get({"inner radius", 19.05e-3, 1e-4, 1, "m", source});
  g.outer_radius = ring.get({"outer radius", 28.6e-3, 1e-4, 1, "m", source});
  g.height = ring.get({"height", 9.5e-3, 1e-5, 10, "m", source});
  g.charge_extension_left = ring.get({"charge extension left", 45e-3, 0, 10, "m", source});
  g.charge_extension_right = ring.get({"charge extension right", 32e-3, 0, 10, "m", source});
  if (!(g.outer_radius > g.inner_radius)) {
    throw InputError("ring: 'ring/outer radius' must exceed 'ring/inner radius'");
  }
  return g;
}

}  // namespace ringfrag
