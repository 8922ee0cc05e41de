// Builders of the ring scenes: the 3D ring on its charge (with the bore pressure it records), the
// ring alone loaded on its bore by the analytic JWL-isentrope pressure (BorePressure, the
// solver-comparison scene, loading mode (a)), and the 2D plane-strain section (the Gurney check,
// an infinitely long cylinder).
// Ring and charge are laid out by `layout` (sph/scenes/ring_layout.hpp; default the
// ring-conforming cylindrical layers, `cubic` the study's lattice, Section 2.7), each particle
// with the mass of its cell's exact volume. Steel where ri <= r < ro and 0 <= z < h; Composition
// B where r < ri and -x1 <= z < h + x2 (REFERENCE.md section 1), its axial layers meeting the
// ring's at z = 0 and z = h.
#include <cmath>
#include <memory>

#include "run_support/ring_dimensions.hpp"
#include "shared_materials/bore_pressure.hpp"
#include "shared_materials/ring_load_table.hpp"
#include "sph/diagnostics.hpp"
#include "sph/scene_outputs.hpp"
#include "sph/scene_registry.hpp"
#include "sph/scenes/ring_layout.hpp"

namespace ringfrag::sph {
namespace {

/// Adds the particles of `sites` that `keep` keeps as material `index` with `role`, numbered
/// from `id` on (every site takes an id, kept or not: the ids are the whole scene's on every
/// rank): mass rho0 V and smoothing length h = factor V^(1/dim) from each site's cell volume V,
/// the h the solver keeps from the first step on (h = factor (m / rho)^(1/dim), `variable
/// smoothing length`); V is about dx^dim in either layout. Returns the indices of the added
/// particles of the innermost radial layer.
/// The sites of a material, handed one at a time to a visitor (ring_layout.hpp).
template <int dim>
using SiteSource = std::function<void(const SiteVisitor<dim>&)>;

template <int dim>
SiteSource<dim> sites_of(const CylinderRegion& region, const LayoutChoice& layout, double dx,
                         std::uint64_t region_key) {
  return [=](const SiteVisitor<dim>& visit) {
    for_each_site<dim>(region, layout, dx, region_key, visit);
  };
}

template <int dim>
std::vector<std::size_t> add_sites(Scene<dim>& scene, const SiteSource<dim>& sites, int index,
                                   Role role, std::uint64_t& id, const ParticleFilter<dim>& keep) {
  const Material& m = *scene.materials[index];
  const double rho = m.reference_density();
  const double factor = smoothing_factor_of(scene.numerics[index], scene.settings);
  std::vector<std::size_t> innermost;
  sites([&](const Site<dim>& site) {
    const std::uint64_t site_id = id++;
    if (keep && !keep(site.position, site_id)) return;
    const Vector3 x3 = in_space(site.position);
    ringfrag::MaterialState state = m.initial_state(site_id, x3);
    if (const ProgrammedBurn* burn = m.burn()) state.lighting_time = burn->lighting_time(x3);
    if (site.radial_layer == 0) innermost.push_back(scene.particles.size());
    const double h = factor * std::pow(site.volume, 1.0 / dim);
    scene.particles.add(site.position, Vec<dim>::Zero(), rho * site.volume, rho,
                        m.initial_specific_internal_energy(), h, index, role, site_id, state);
  });
  scene.filtered = static_cast<bool>(keep);
  return innermost;
}

/// Copy of the case with the detonation point defaulting to `point` (m).
Parameters with_default_detonation_point(const Parameters& p, const std::string& point) {
  Parameters copy = p;
  if (!copy.has("explosive/programmed burn/detonation point")) {
    copy.set("explosive/programmed burn/detonation point", point);
  }
  if (!copy.has("explosive/eos")) copy.set("explosive/eos", "JWL");
  return copy;
}

/// Copy of the case with the rings' SPH numerics as its defaults:
/// - the study's uncorrected velocity gradient (Eq. 1). With the Randles-Libersky correction
///   (the solver's default for strength materials) the 1:1 ring without damage broke into 8
///   pieces at 110 us, which a ring without a fracture model must not do (the study's Figure 1);
///   uncorrected it stays one piece to 120 us (docs/sph.md, "Velocity-gradient correction in
///   the rings");
/// - the steel's density diffusion, delta = 0.1 (Molteni & Colagrossi 2009's value): without it
///   the wall carries a layer-to-layer density mode excited at the bore, and 17 % of the 1:1
///   ring failed by its tension (docs/sph.md, "Density diffusion"). Not the solver's default:
///   it damps elastic waves (the oscillating plate lost 20 % of its amplitude, the rubber rings
///   their rebound), which the rings, in plastic flow from the first microseconds, do not carry;
/// - the free-surface corrections for the empty part of the steel's support, in the continuity
///   equation (`divergence correction`: uncorrected, the end faces read the isochoric expansion
///   as a dilatation and 5.9 % of the ring failed before its first separation at 0.879 mm; docs/
///   sph.md "The end faces") and in the momentum equation (`momentum correction`: uncorrected,
///   the faces passed on 0.84-0.87 of the hoop stress' curvature force and the ring decelerated
///   less than the FE's on the same load; docs/sph.md "The hoop force"). Together, as each
///   alone trades one error against the other;
/// - the steel's h = 1.5 (m / rho)^(1/3), a support of 3 dx: the wall stretches along the hoop
///   to about 2.2 dx between neighbours by its first separation (r / r0 = 2.2), beyond the core
///   of the case's 2.4 dx support, and at 0.879 mm the damage-free wall lost its hoop stress from
///   40 us (573 MPa at 60 us against the FE's 1038); at 1.5 dx it holds (1086 MPa), the FE-SPH
///   velocity difference to 120 us falls from 7.7 to 2.2 % and the ring breaks into as many
///   fragments as at 1.5 mm (docs/fem_replay_check.md, "The steel's kernel length"). Fewer,
///   longer steps (dt goes as h) keep the cost;
/// - the steel's viscosity reconstruction (`linear`) and no artificial stress: Monaghan's
///   viscosity on every approaching pair resisted the wall's isochoric thinning like a strength
///   of its own, and the wall carried 10 % more hoop stress than its flow stress; reconstructed,
///   the replayed 1:1 ring follows the FE on the same load within 0.6 % (1.9 % before) and
///   carries 1.04-1.05 of its flow stress, and its two-sided linear term holds the wall together
///   without the artificial stress, which had taken 6 % of the hoop force (docs/sph.md, "The
///   viscosity in plastic flow");
/// - with both surface corrections, the surface layers' strain rate read with the momentum
///   correction's L (`surface strain rate`): uncorrected, a face layer read its hoop and axial
///   rates at ~0.8 and an edge at ~0.65 of the motion's, and accumulated less plastic strain
///   than its own hoop strain (0.31 against 0.55 at the outer top corner at 60 us); corrected,
///   the 1:1 ring's first separation comes with the FE's on the same load (75 us both, 85 us
///   before) and the velocity L2 to it falls from 3.2 to 1.0 % (docs/sph.md, "The surface
///   strain rate"); and the momentum correction's eigenvalues raised to 0.6, not 0.75 (`momentum
///   correction floor`): at 0.75 the thinning wall passed on 0.88-0.94 of its hoop force and the
///   ring decelerated less than the FE's on the same load (1.0-1.6 % L2 damage off, 0.3-0.8 %
///   at 0.6), and at 0.879 mm it broke into 8 pieces, at 0.6 into the 1.5-mm ring's 7.
Parameters with_ring_numerics(const Parameters& p) {
  Parameters copy = p;
  set_default(copy, "gradient correction", "false");
  set_default(copy, "divergence correction", "true");
  set_default(copy, "momentum correction", "true");
  // (not for the bonds, which integrate their own density, nor a steel without strength)
  const bool bonds = copy.get_string("steel/sph/formulation", "") == "total Lagrangian";
  const bool fluid = copy.get_string("steel/hardening", "") == "none";
  if (!bonds && !fluid) {
    set_default(copy, "steel/sph/density diffusion", "0.1");
    set_default(copy, "steel/sph/smoothing length factor", "1.5");
    set_default(copy, "steel/sph/viscosity reconstruction", "linear");
    set_default(copy, "steel/sph/artificial stress", "0");
  }
  const bool corrections = copy.get_bool("divergence correction", false) &&
                           copy.get_bool("momentum correction", false) &&
                           !copy.get_bool("gradient correction", true);
  if (corrections) {
    set_default(copy, "surface strain rate", "momentum correction");
    set_default(copy, "momentum correction floor", "0.6");
  }
  return copy;
}

/// The charge's particle spacing over the case's dx, `explosive/sph/particle spacing factor`
/// (default 1): a coarser charge (issue 14; docs/charge.md). The products need
/// not be resolved as finely as the steel, and at the study's dx 88 % of the 1:1 ring's
/// particles are explosive. The `fine layers` next to the bore keep the steel's dx: the push of
/// Eq. 1's pairs across the density ratio carries an error that grows with the products'
/// spacing there. Each particle's h is factor x its own cell's size, so pairs across a spacing
/// step use h_ab = (h_a + h_b) / 2.
struct ChargeSpacing {
  double factor = 1;    ///< the core's spacing / dx [-]
  int fine_layers = 0;  ///< radial layers of spacing dx next to the bore [-]
};

ChargeSpacing read_charge_spacing(const Parameters& p) {
  const Scope sph(p, "explosive/sph");
  ChargeSpacing c;
  c.factor = sph.get({"particle spacing factor", 1.0, 1.0, 4.0, "-",
                      "the charge's particle spacing / dx (1: the steel's)"});
  c.fine_layers = static_cast<int>(sph.get(
      {"fine layers", 0.0, 0, 100, "-", "radial layers at dx next to the bore (coarser charge)"}));
  return c;
}

/// The charge's sites: at dx in its `fine_layers` outermost layers (r >= ri - n dx) and at
/// factor dx inside them, both sharing the axial faces of `charge`.
template <int dim>
SiteSource<dim> charge_sites(const CylinderRegion& charge, const LayoutChoice& layout, double dx,
                             const ChargeSpacing& spacing) {
  const double fine_width = std::min(spacing.fine_layers * dx, charge.outer_radius);
  if (spacing.factor == 1.0 || fine_width <= 0) {
    return sites_of<dim>(charge, layout, spacing.factor * dx, 1);
  }
  CylinderRegion fine = charge, core = charge;
  fine.inner_radius = core.outer_radius = charge.outer_radius - fine_width;
  return [=](const SiteVisitor<dim>& visit) {
    for_each_site<dim>(fine, layout, dx, 1, visit);
    if (core.outer_radius > 0) for_each_site<dim>(core, layout, spacing.factor * dx, 2, visit);
  };
}

/// The products that can no longer act on the ring (issue 14; docs/charge.md): beyond `margin`
/// below its lower face (z < -margin) and moving down faster than their sound speed (v_z + c < 0),
/// or above its upper face (z > height + margin) and moving up faster (v_z - c > 0). No signal of
/// such a particle reaches the ring: it travels at most at c relative to the gas, and the gas
/// further out moves out faster still (the products' axial rarefaction). `margin` keeps them out of
/// the pairs of the products that touch the ring.
std::function<bool(const Vec<3>&, const Vec<3>&, double)> products_out_of_reach(double height,
                                                                                double margin) {
  return [height, margin](const Vec<3>& x, const Vec<3>& v, double c) {
    return (x[2] < -margin && v[2] + c < 0) || (x[2] > height + margin && v[2] - c > 0);
  };
}

}  // namespace

Scene<3> build_ring(const Parameters& parameters, const ParticleFilter<3>& keep) {
  const ringfrag::RingDimensions d = read_ring_dimensions(parameters);
  // Point initiation on the axis at the free end of the 45 mm extension (REFERENCE.md section 1).
  const Parameters p = with_default_detonation_point(
      with_ring_numerics(parameters), "0, 0, " + std::to_string(-d.charge_extension_left));
  Scene<3> s = start_scene<3>("ring", p, 1.5e-3, 120e-6);
  const double dx = s.settings.particle_spacing;
  add_material(s, p, "steel");
  add_material(s, p, "explosive");

  const LayoutChoice layout = read_layout(p);
  const CylinderRegion steel{d.inner_radius, d.outer_radius, {0.0, d.height}};
  const CylinderRegion charge{
      0.0,
      d.inner_radius,
      {-d.charge_extension_left, 0.0, d.height, d.height + d.charge_extension_right}};
  std::uint64_t id = 0;
  add_sites<3>(s, sites_of<3>(steel, layout, dx, 0), 0, Role::ring, id, keep);
  const ChargeSpacing spacing = read_charge_spacing(p);
  add_sites<3>(s, charge_sites<3>(charge, layout, dx, spacing), 1, Role::explosive, id, keep);
  // Far-away products no longer act on the ring: remove them (domain box, case parameters).
  const Scope ring(p, "ring");
  const double radius = ring.get({"domain radius", 4.0 * d.outer_radius, 1e-3, 100, "m",
                                  "particles beyond it are removed (default 4 ro)"});
  const double margin = ring.get({"domain axial margin", 2.0 * d.outer_radius, 0, 100, "m",
                                  "beyond the charge ends (default 2 ro)"});
  s.boundaries.domain_lower = Vec<3>(-radius, -radius, -d.charge_extension_left - margin);
  s.boundaries.domain_upper = Vec<3>(radius, radius, d.height + d.charge_extension_right + margin);
  // Products out of the ring's reach are removed too (their energy booked as the box's), from
  // one support of the products' largest h beyond the ring's faces by default.
  const double largest_support = 2.0 * s.settings.max_smoothing_growth *
                                 smoothing_factor_of(s.numerics[1], s.settings) * spacing.factor *
                                 dx;
  if (ring.get_bool("drop unreachable products", true)) {
    const double drop_margin =
        ring.get({"drop margin", largest_support, 0, 1, "m",
                  "beyond the ring's faces (default one support of the products' largest h)"});
    s.boundaries.out_of_reach = products_out_of_reach(d.height, drop_margin);
  }
  return s;
}

Scene<3> build_ring_pressure(const Parameters& parameters, const ParticleFilter<3>& keep) {
  // The same formulation as the ring on its charge, so the two loadings compare like for like.
  const Parameters p = with_ring_numerics(parameters);
  const ringfrag::RingDimensions d = read_ring_dimensions(p);
  Scene<3> s = start_scene<3>("ring pressure", p, 1.5e-3, 30e-6);
  const double dx = s.settings.particle_spacing;
  add_material(s, p, "steel");
  const CylinderRegion steel{d.inner_radius, d.outer_radius, {0.0, d.height}};
  std::uint64_t id = 0;
  // The bore surface: the innermost layer (cylindrical: the layer at ri + dr / 2; cubic: the
  // lattice points with r < ri + dx). Its particles share the bore's area 2 pi ri h in
  // proportion to their cell volumes (an equal share of the layer's circumference and height
  // for each), so the total force is exact; the force pushes along -n, n = -r_hat (the ring's
  // outward normal at the bore points to the axis). The ring's mass is exact in every layout
  // (its cells tile the annulus), so each section's acceleration F / M is the real ring's and
  // the load needs no rescaling (before the layouts of issue 13 the cubic lattice's ring was
  // 3.3 % light at dx = 1.5 mm and the load was scaled by the mass ratio to hide it).
  const SiteSource<3> sites = sites_of<3>(steel, read_layout(p), dx, 0);
  const std::vector<std::size_t> surface = add_sites<3>(s, sites, 0, Role::ring, id, keep);
  // The layer's sums over all its sites, on every rank (a rank holds only its share of them).
  const double rho = s.materials[0]->reference_density();
  double radius_sum = 0, surface_volume = 0;
  std::size_t surface_sites = 0;
  sites([&](const Site<3>& site) {
    if (site.radial_layer != 0) return;
    radius_sum += std::hypot(site.position[0], site.position[1]);
    surface_volume += rho * site.volume / rho;  // m / rho of its particle, to the bit
    ++surface_sites;
  });
  if (surface_sites == 0) {
    throw InputError("ring pressure: no particle on the bore (dx too large?)");
  }
  Particles<3>& q = s.particles;
  const double bore_area = 2.0 * 3.14159265358979323846 * d.inner_radius * d.height;
  for (std::size_t a : surface) {
    const double r = std::hypot(q.position[a][0], q.position[a][1]);
    q.surface_area[a] = bore_area * (q.mass[a] / q.density[a]) / surface_volume;
    q.surface_normal[a] = Vec<3>(-q.position[a][0] / r, -q.position[a][1] / r, 0.0);
  }
  // The loading (`bore/loading = analytic | table`, shared_materials/bore_pressure.hpp). For the
  // analytic one the bore's initial radius is the surface layer's mean radius, so that V = 1 at
  // t = 0 on average (the layer's particles sit between ri and ri + dx).
  const std::shared_ptr<const BoreLoading> bore =
      make_bore_pressure(Scope(p, "bore"), radius_sum / surface_sites, -d.charge_extension_left);
  if (make_end_pressure(Scope(p, "bore")).lower) {
    throw InputError(
        "ring pressure: 'bore/end loading = table' (the recorded load on the end faces) is "
        "applied by the FE model only; the SPH scene loads the bore alone (docs/sph.md, "
        "\"Recorded bore loading\")");
  }
  // The pressure pushes on each bore section's current circumference over its initial height
  // (the loading has no axial flow of the products): a particle's share of the loaded area
  // grows as r / r0, exactly as the FE model's bore faces (fem/model.cpp, bore_load).
  const double r0 = radius_sum / surface_sites;
  s.boundaries.surface_pressure = [bore, r0](double t, const Vec<3>& x) {
    const double r = std::hypot(x[0], x[1]);
    return bore->pressure(t, x[2], r) * (r / r0);
  };
  // `bore/loading = recorded load`: the ring on its charge's recorded specific force on each
  // cell of the section, on the material that started there (ring_load_table.hpp); the bore
  // pressure is then 0.
  // A particle stands for the layer cell around it (cylindrical layout: (ro - ri) / n_r by
  // h / n_z, n = round(extent / dx)); g is the mean over the recording's cells weighted by their
  // shares of it, so the recorded force lands on the same material at any replay dx.
  if (const auto load = make_recorded_load(Scope(p, "bore"))) {
    s.boundaries.surface_pressure = nullptr;
    const SectionCells layers = section_cells(d.inner_radius, d.outer_radius, d.height, dx);
    const double dr = layers.r_width, dz = layers.z_width;
    s.boundaries.body_acceleration = [load, dr, dz](double t, const Vec<3>& x0, const Vec<3>& x) {
      const double r0 = std::hypot(x0[0], x0[1]);
      const RingLoadSample g = load->acceleration(
          t, load->overlap(r0 - 0.5 * dr, r0 + 0.5 * dr, x0[2] - 0.5 * dz, x0[2] + 0.5 * dz));
      const double r = std::hypot(x[0], x[1]);
      return Vec<3>(g.radial * x[0] / r, g.radial * x[1] / r, g.axial);
    };
  }
  return s;
}

Scene<2> build_gurney(const Parameters& parameters, const ParticleFilter<2>& keep) {
  const ringfrag::RingDimensions d = read_ring_dimensions(parameters);
  // Line initiation on the axis of the infinitely long cylinder: the centre of the section.
  const Parameters p = with_default_detonation_point(parameters, "0, 0, 0");
  Scene<2> s = start_scene<2>("gurney", p, 0.5e-3, 25e-6);
  const double dx = s.settings.particle_spacing;
  add_material(s, p, "steel");
  add_material(s, p, "explosive");
  const LayoutChoice layout = read_layout(p);
  std::uint64_t id = 0;
  add_sites<2>(s, sites_of<2>({d.inner_radius, d.outer_radius, {}}, layout, dx, 0), 0, Role::ring,
               id, keep);
  add_sites<2>(s, charge_sites<2>({0.0, d.inner_radius, {}}, layout, dx, read_charge_spacing(p)), 1,
               Role::explosive, id, keep);
  const double radius = 5.0 * d.outer_radius;
  s.boundaries.domain_lower = Vec<2>(-radius, -radius);
  s.boundaries.domain_upper = Vec<2>(radius, radius);
  return s;
}

namespace {
const bool registered_0 = register_scene<3>("ring", {build_ring, add_bore_pressure_output, true});
const bool registered_1 =
    register_scene<3>("ring pressure", {build_ring_pressure, add_tracer_output, true});
const bool registered_2 = register_scene<2>("gurney", {build_gurney, nullptr, true});
}  // namespace

}  // namespace ringfrag::sph
