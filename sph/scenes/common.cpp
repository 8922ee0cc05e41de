#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "run_support/memory_budget.hpp"
#include "sph/scene.hpp"

namespace ringfrag::sph {

namespace {

/// The total-Lagrangian entries of a material's `sph` subsection (sph/total_lagrangian.hpp).
void read_bond_numerics(const Scope& sph, MaterialNumerics& n) {
  // Ganzenmueller 2015's hourglass control on the bonds: alpha, with the P-wave modulus rho c^2
  // (docs/sph.md "Total-Lagrangian steel" for the value)
  // Off by default: with alpha = 1 the 1:1 ring on its recorded load decelerated 7 % more than
  // the FE to 60 us with a 10 % energy error; without, it stays within 1 % of the FE.
  n.hourglass_control =
      sph.get({"hourglass control", 0.0, 0, 100, "-", "alpha of Ganzenmueller 2015 (bonds)"});
  // The bonded particles' bulk viscosity: LS-DYNA's *CONTROL_BULK_VISCOSITY defaults, as the FE's
  n.bulk_viscosity_linear =
      sph.get({"bulk viscosity linear", 0.06, 0, 10, "-", "Q1, LS-DYNA default (bonds)"});
  n.bulk_viscosity_quadratic =
      sph.get({"bulk viscosity quadratic", 1.5, 0, 10, "-", "Q2, LS-DYNA default (bonds)"});
  // A failed particle cuts the bonds it lies on within this factor times its spacing
  // (sph/crack_surface.hpp: 0.75 > 1/sqrt 2 cuts every bond across a complete failed layer)
  n.crack_cut_radius =
      sph.get({"crack cut radius", 0.0, 0, 2, "-", "x V0^(1/dim); 0: no cuts (bonds)"});
}

}  // namespace

MaterialEntry read_material(const Parameters& parameters, const std::string& name) {
  MaterialEntry entry;
  const Scope scope(parameters, name);
  entry.material = make_material(scope);
  const bool strength = entry.material->hardening() != nullptr;
  const bool explosive = entry.material->burn() != nullptr;
  const Scope sph = scope.sub("sph");
  // Monaghan viscosity: the study's HE values Q1 = 1.5 (linear), Q2 = 2.0 (quadratic) for the
  // explosive (Section 2.7); Monaghan's standard 1 and 2 otherwise.
  entry.numerics.viscosity_linear = sph.get(
      {"viscosity linear", explosive ? 1.5 : 1.0, 0, 10, "-", "alpha of Monaghan 1992 (Q1)"});
  entry.numerics.viscosity_quadratic =
      sph.get({"viscosity quadratic", 2.0, 0, 10, "-", "beta of Monaghan 1992 (Q2)"});
  // `linear`: between two of this material's particles the viscosity reads only the relative
  // velocity their velocity gradients do not explain (Frontiere, Raskin & Owen 2017's linear
  // reconstruction, van Leer limited), its linear term two-sided; `none`: Monaghan 1992's on
  // every approaching pair, which in isochoric plastic flow resists like a strength of its own
  // (docs/sph.md, "The viscosity in plastic flow"). The ring scenes' steel: linear.
  const std::string reconstruction = sph.get_string("viscosity reconstruction", "none");
  entry.numerics.viscosity_reconstruction =
      select_by_name(sph.path("viscosity reconstruction"), reconstruction, {"none", "linear"}) == 1;
  // updated Lagrangian: Eq. 1 between every pair; total Lagrangian: bonds between the
  // material's particles from their initial places (sph/total_lagrangian.hpp, docs/sph.md
  // "Total-Lagrangian steel"), for strength materials.
  const std::string formulation = sph.get_string("formulation", "updated Lagrangian");
  entry.numerics.total_lagrangian = select_by_name(sph.path("formulation"), formulation,
                                                   {"updated Lagrangian", "total Lagrangian"}) == 1;
  if (entry.numerics.total_lagrangian && !strength) {
    throw InputError(sph.path("formulation") + " = total Lagrangian needs a strength material (" +
                     scope.path("hardening") + " is none)");
  }
  // Artificial stress against the tensile instability (Gray, Monaghan & Swift 2001, eps = 0.3)
  // on by default for strength materials in the updated-Lagrangian formulation; the bonds have
  // no tensile instability.
  const bool tensile_instability = strength && !entry.numerics.total_lagrangian;
  entry.numerics.artificial_stress = sph.get({"artificial stress", tensile_instability ? 0.3 : 0.0,
                                              0, 2, "-", "epsilon of Gray et al. 2001"});
  if (entry.numerics.total_lagrangian && entry.numerics.artificial_stress > 0) {
    throw InputError(sph.path("artificial stress") +
                     " > 0 with the total-Lagrangian formulation: its bonds need none (set 0)");
  }
  // A material's own h / dx (0: the case's `smoothing length factor`): docs/fem_replay_check.md,
  // the steel's kernel length against the FE
  entry.numerics.smoothing_factor =
      sph.get({"smoothing length factor", 0.0, 0, 3, "-", "h / (m/rho)^(1/dim); 0: the case's"});
  if (entry.numerics.smoothing_factor > 0 && entry.numerics.smoothing_factor < 0.5) {
    throw InputError(sph.path("smoothing length factor") + " must be 0 (the case's) or 0.5-3");
  }
  // Density diffusion (Molteni & Colagrossi 2009) in the continuity equation of a strength
  // material's particles, against the layer-to-layer density mode of the rings' walls; off by
  // default (it damps elastic waves), 0.1 in the ring scenes (docs/sph.md, "Density
  // diffusion"). The bonds integrate their own density.
  entry.numerics.density_diffusion =
      sph.get({"density diffusion", 0.0, 0, 1, "-", "delta of Molteni & Colagrossi 2009"});
  if (entry.numerics.density_diffusion > 0 && (!strength || entry.numerics.total_lagrangian)) {
    throw InputError(sph.path("density diffusion") +
                     " > 0 needs an updated-Lagrangian strength material (set 0)");
  }
  if (entry.numerics.viscosity_reconstruction && (!strength || entry.numerics.total_lagrangian)) {
    throw InputError(sph.path("viscosity reconstruction") +
                     " = linear needs an updated-Lagrangian strength material (set none)");
  }
  if (entry.numerics.total_lagrangian) read_bond_numerics(sph, entry.numerics);
  return entry;
}

void set_default(Parameters& parameters, const std::string& path, const std::string& value) {
  if (!parameters.has(path)) parameters.set(path, value);
}

std::string exact_number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

ElasticSolid elastic_solid_defaults(Parameters& p, const std::string& name,
                                    const std::string& scene, double youngs_modulus,
                                    double poisson_ratio, double density) {
  set_default(p, name + "/eos", "Mie-Gruneisen");
  set_default(p, name + "/hardening", "elastic");
  set_default(p, name + "/damage", "none");
  set_default(p, name + "/youngs modulus", exact_number(youngs_modulus));
  set_default(p, name + "/poisson ratio", exact_number(poisson_ratio));
  set_default(p, name + "/Mie-Gruneisen/reference density", exact_number(density));
  set_default(p, name + "/Mie-Gruneisen/S1", "0");
  set_default(p, name + "/Mie-Gruneisen/gamma0", "0");
  ElasticSolid e;
  e.youngs_modulus = p.get_double(name + "/youngs modulus");
  e.poisson_ratio = p.get_double(name + "/poisson ratio");
  e.density = p.get_double(name + "/Mie-Gruneisen/reference density");
  const double bulk = e.youngs_modulus / (3.0 * (1.0 - 2.0 * e.poisson_ratio));
  e.bulk_sound_speed = std::sqrt(bulk / e.density);
  const std::string c0_path = name + "/Mie-Gruneisen/c0";
  if (p.has(c0_path)) {
    const double given = p.get_double(c0_path);
    if (std::fabs(given - e.bulk_sound_speed) > 1e-3 * e.bulk_sound_speed) {
      std::cerr << "ringfrag-sph: warning: " << scene << ": " << c0_path << " = " << given
                << " m/s differs from sqrt(K / rho0) = " << e.bulk_sound_speed
                << " m/s of (E, nu)\n";
    }
  } else {
    p.set(c0_path, exact_number(e.bulk_sound_speed));
  }
  return e;
}

void require_particle_memory(double count, double dx) {
  // Peak resident memory per particle of ring runs (summary.json, 34,000 particles: 6.2 kB,
  // falling with the count towards the per-particle share): 4 kB is the estimate.
  constexpr double kBytesPerParticle = 4000;
  std::ostringstream remedy;
  remedy << "increase the particle spacing dx = " << dx << " m (--dx)";
  require_memory(count, kBytesPerParticle, "particles", remedy.str());
}

double read_spacing(const Parameters& parameters, double fallback) {
  return parameters.get_double_in("dx", fallback, 1e-9, 10);
}

SimulationSettings read_settings(const Parameters& parameters, double spacing) {
  SimulationSettings s;
  s.kernel = kernel_from_name(parameters.get_string("kernel", "cubic spline"));
  s.cfl = parameters.get_double_in("cfl", 0.3, 1e-3, 1.0);
  s.particle_spacing = spacing;
  s.smoothing_factor = parameters.get_double_in("smoothing length factor", 1.2, 0.5, 3.0);
  s.variable_smoothing = parameters.get_bool("variable smoothing length", true);
  s.max_smoothing_growth = parameters.get_double_in("max smoothing growth", 2.0, 1.0, 10.0);
  s.gradient_correction = parameters.get_bool("gradient correction", true);
  // off | full | divergence: docs/sph.md, "The dust: what fails and why"
  const std::string interface = parameters.get_string("interface gradient correction", "off");
  s.interface_gradient_correction = static_cast<InterfaceCorrection>(
      select_by_name("interface gradient correction", interface, {"off", "full", "divergence"}));
  s.divergence_correction = parameters.get_bool("divergence correction", false);
  s.momentum_correction = parameters.get_bool("momentum correction", false);
  s.momentum_correction_floor =
      parameters.get_double_in("momentum correction floor", 0.75, 0.3, 1.0);
  // uncorrected | momentum correction: docs/sph.md, "The surface strain rate"
  const std::string surface_rate = parameters.get_string("surface strain rate", "uncorrected");
  s.surface_strain_rate = static_cast<SurfaceStrainRate>(
      select_by_name("surface strain rate", surface_rate, {"uncorrected", "momentum correction"}));
  if (s.surface_strain_rate == SurfaceStrainRate::momentum_correction &&
      (!s.divergence_correction || !s.momentum_correction || s.gradient_correction)) {
    throw InputError(
        "surface strain rate = momentum correction reads the momentum correction's L in the "
        "surface layers the divergence correction finds: it needs 'divergence correction = "
        "true', 'momentum correction = true' and 'gradient correction = false'");
  }
  s.neighbour_skin = parameters.get_double_in("neighbour skin", 0.15, 0.0, 1.0);
  s.strength_cost_weight = parameters.get_double_in("strength cost weight", 1.5, 0.1, 100.0);
  s.artificial_stress_across_materials =
      parameters.get_bool("artificial stress across materials", true);
  // continuity (Eq. 1) | summation: docs/sph.md, "The gas"
  const std::string fluid_density = parameters.get_string("fluid density", "continuity");
  s.fluid_summation_density =
      select_by_name("fluid density", fluid_density, {"continuity", "summation"}) == 1;
  // Eq. 1 (the study's) | volume: docs/sph.md, "The gas"
  const std::string pair_form = parameters.get_string("interface pair form", "Eq. 1");
  s.interface_volume_form =
      select_by_name("interface pair form", pair_form, {"Eq. 1", "volume"}) == 1;
  // full stress (Eq. 1) | pressure: docs/sph.md, "The gas"
  const std::string traction = parameters.get_string("interface traction", "full stress");
  s.interface_pressure_contact =
      select_by_name("interface traction", traction, {"full stress", "pressure"}) == 1;
  // compatible (total energy conserved) | trapezoidal (Eq. 1's rate): docs/sph.md, "The
  // compatible energy equation"
  const std::string energy = parameters.get_string("energy equation", "compatible");
  s.compatible_energy =
      select_by_name("energy equation", energy, {"compatible", "trapezoidal"}) == 0;
  return s;
}

}  // namespace ringfrag::sph
