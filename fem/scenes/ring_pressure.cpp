// The ring alone under the analytic explosive bore pressure (loading mode (a)) or a recorded
// table (`bore/loading = table`); and the refusal of the SPH-only scene 'ring', which models the
// explosive charge.
#include <cmath>

#include "fem/scenes.hpp"
#include "run_support/ring_dimensions.hpp"
#include "run_support/tracers.hpp"
#include "shared_materials/bore_pressure.hpp"
#include "shared_materials/ring_load_table.hpp"

namespace ringfrag::fem {
namespace {

Scene ring_pressure(const Parameters& p) {
  Scene s = start_scene(p, "ring pressure", 30e-6);
  const RingDimensions d = read_ring_dimensions(p);
  // Elements around the ring: 0 = the mean circumference over h. Fewer (longer in the hoop
  // direction) refine the axisymmetric (r, z) section at a fraction of the cost: the mesh
  // convergence study of docs/fem.md ("Inversions").
  const int around = static_cast<int>(p.get_integer("fem/elements around", 0, 0, 100000));
  s.mesh = ring_mesh(d.inner_radius, d.outer_radius, d.height, s.element_size, around);
  s.tracer_ring = d;
  s.tracer_filter_length = read_tracer_filter_length(p);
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
  // The end faces' load recorded with the charge (`bore/end loading = table`), or free ends.
  const EndLoading end = make_end_pressure(Scope(p, "bore"));
  // `bore/loading = recorded load`: the ring on its charge's recorded specific force on each cell
  // of the section, on the material that started there (ring_load_table.hpp); 0 on the bore.
  if (const auto load = make_recorded_load(Scope(p, "bore"))) {
    if (end.lower) {
      throw InputError(
          "'bore/end loading = table' with 'bore/loading = recorded load': the recorded ring "
          "load already holds the products' push on the end faces; drop the end tables");
    }
    s.recorded_load = load;
  }
  if (end.lower) {
    s.end_pressure = [end](double t, double r, bool upper) {
      return (upper ? end.upper : end.lower)->pressure(t, r, r);
    };
  }
  return s;
}

Scene refuse_ring(const Parameters&) {
  throw InputError(
      "scene 'ring' models the explosive charge, which the FE model does not; "
      "run the ring under the analytic bore loading instead: "
      "cases/ring_*_pressure.prm (scene 'ring pressure')");
}

const bool registered_0 = register_scene("ring pressure", ring_pressure);
const bool registered_1 = register_scene("ring", refuse_ring);

}  // namespace
}  // namespace ringfrag::fem
