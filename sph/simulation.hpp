// The SPH solver: the study's Eq. 1 with Monaghan viscosity and Gray-Monaghan artificial stress,
// leapfrog (kick-drift-kick) in time, boundary conditions by ghost particles.
//
// One step from t^n to t^{n+1} = t^n + dt:
//   1. kick     v^{n+1/2} = v^n + dt/2 a^n
//   2. drift    x^{n+1} = x^n + dt v^{n+1/2}; periodic wrap; particles leaving the domain removed
//   3. ghosts   periodic images and wall mirrors of the particles near a boundary
//   4. neighbours (cell list)
//   5. rates    velocity gradient L for the seam (same-material neighbours, corrected kernel
//               gradient for strength materials); d rho/dt and de/dt (Eq. 1, all neighbours)
//               with v^{n+1/2} and sigma^n
//   6. update   rho, e, h; the shared constitutive seam gives sigma^{n+1}, p, c per particle;
//               then e is corrected to the trapezoidal rule (sigma^n + sigma^{n+1}) / 2 : ...,
//               which makes the energy balance second order in dt
//   7. forces   a^{n+1} (Eq. 1, symmetric form) with sigma^{n+1}
//   8. kick     v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}
// Sign convention: Cauchy stress, tension positive; Eq. 1 is written for sigma = -p I + s as
//   d rho_a/dt = rho_a sum_b (m_b / rho_b) (v_a - v_b) . grad_a W_ab
//   dv_a/dt = sum_b m_b (sigma_a / rho_a^2 + sigma_b / rho_b^2 - Pi_ab I + R_ab f_ab^n) grad_a W_ab
//   de_a/dt = (sigma_a / rho_a^2) : sum_b m_b (v_b - v_a) (x) grad_a W_ab
//             + 1/2 sum_b m_b Pi_ab (v_a - v_b) . grad_a W_ab
//             - 1/2 sum_b m_b f_ab^n (R_a + R_b) : (v_a - v_b) (x) grad_a W_ab
// which conserves total energy with the momentum equation. With `momentum correction` the pairs
// of one strength material read S L^T in place of S = sigma / rho^2, in both equations
// (SimulationSettings::momentum_correction). Particle sums are gathered per
// particle in a fixed neighbour order, so results do not depend on the number of threads.
#pragma once
#include <array>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shared_materials/material.hpp"
#include "sph/crack_surface.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_sums.hpp"
#include "sph/parallel/ghost_update.hpp"
#include "sph/particles.hpp"
#include "sph/total_lagrangian.hpp"

namespace ringfrag {
class Archive;
}

namespace ringfrag::sph {

template <int dim>
class DomainDecomposition;

/// SPH settings of one material (artificial viscosity and stress act per material pair).
struct MaterialNumerics {
  double viscosity_linear = 1.0;     ///< alpha (Monaghan 1992) [-]
  double viscosity_quadratic = 2.0;  ///< beta [-]
  /// The pair viscosity between two particles of this (updated-Lagrangian strength) material acts
  /// on the part of their approach that their velocity gradients do not explain, and its linear
  /// term on receding pairs too (pair_sums.hpp, `reconstructed_viscosity`; docs/sph.md "The
  /// viscosity in plastic flow"); false: Monaghan 1992's Pi_ab on every approaching pair
  bool viscosity_reconstruction = false;
  double artificial_stress = 0.0;  ///< epsilon of Gray et al. 2001 (0: off) [-]
  /// delta of Molteni & Colagrossi 2009's density diffusion, d rho/dt += delta h c lap(rho)
  /// over the material's own particles (0: off; updated-Lagrangian strength materials) [-]
  double density_diffusion = 0.0;
  /// h / (m / rho)^(1/dim) of this material's particles; 0: the case's `smoothing length
  /// factor` (SimulationSettings::smoothing_factor) [-]
  double smoothing_factor = 0.0;
  /// Total-Lagrangian bonds for this (strength) material instead of Eq. 1's pairs between its
  /// particles (sph/total_lagrangian.hpp)
  bool total_lagrangian = false;
  double hourglass_control = 0.0;         ///< alpha of Ganzenmueller 2015 on the bonds [-]
  double bulk_viscosity_linear = 0.06;    ///< Q1 of the bonded particles' bulk viscosity [-]
  double bulk_viscosity_quadratic = 1.5;  ///< Q2 [-]
  /// A failed particle cuts the bonds it lies on, within this factor times its spacing
  /// V0^(1/dim) of the bond (sph/crack_surface.hpp; 0: it cuts only its own) [-]
  double crack_cut_radius = 0.0;
};

/// Periodicity along one axis: x in [lower, upper).
struct PeriodicAxis {
  int axis;
  double lower, upper;
};

/// Rigid frictionless plane x[axis] = position; the material is on the side `side` (+1/-1).
struct RigidWall {
  int axis;
  double position;
  int side;
};

template <int dim>
struct Boundaries {
  std::vector<PeriodicAxis> periodic;
  std::vector<RigidWall> walls;
  /// Particles outside this box are removed (they no longer interact): the products far from
  /// the ring, for example. Infinite by default.
  Vec<dim> domain_lower = Vec<dim>::Constant(-INFINITY);
  Vec<dim> domain_upper = Vec<dim>::Constant(INFINITY);
  /// A particle of the explosive (Role::explosive) for which this returns true at its position,
  /// velocity and sound speed is removed, as one outside the box: the ring scenes' products that
  /// can no longer act on the ring (sph/scenes/cylinders.cpp, `products_out_of_reach`). None by
  /// default.
  std::function<bool(const Vec<dim>&, const Vec<dim>&, double)> out_of_reach;
  /// Pressure [Pa] on particles with surface_area > 0, as a function of time and position.
  std::function<double(double, const Vec<dim>&)> surface_pressure;
  /// Specific force [m/s^2] on every active particle as a function of time, its initial and its
  /// current position (the recorded ring load, shared_materials/ring_load_table.hpp); none by
  /// default.
  std::function<Vec<dim>(double, const Vec<dim>&, const Vec<dim>&)> body_acceleration;
};

/// The `interface gradient correction` of SimulationSettings.
enum class InterfaceCorrection { off, full, divergence };
/// The `surface strain rate` of SimulationSettings.
enum class SurfaceStrainRate { uncorrected, momentum_correction };

struct SimulationSettings {
  KernelType kernel = KernelType::cubic_spline;
  double cfl = 0.3;             ///< Courant number of the time step
  double particle_spacing = 0;  ///< initial lattice spacing dx [m] (artificial stress)
  /// h = h_factor (m / rho)^(1/dim), clamped to [0.5, max_smoothing_growth] x its value at the
  /// reference density, h_factor (m / rho0)^(1/dim)
  bool variable_smoothing = true;
  double smoothing_factor = 1.2;      ///< h / dx
  double max_smoothing_growth = 2.0;  ///< h <= growth * h at rest
  double min_time_step = 1e-14;       ///< floor; below it the run stops [s]
  /// Ceiling of the time step [s], none by default. For a scene whose initial state carries no
  /// signal speed (the cold inflow of the Noh implosion: c ~ 0, no acceleration, no pair
  /// compression measured yet) the CFL limit would be unbounded; the scene sets it.
  double max_time_step = INFINITY;
  /// Correct the velocity gradient for truncated kernel support (free surfaces, interfaces).
  bool gradient_correction = true;
  /// Where a strength material's support holds another material (its velocity gradient sums
  /// its own material only, so its support is truncated there), correct the gradient even when
  /// gradient_correction is off: `full` (strain rate and continuity) or `divergence` (the
  /// continuity equation only; the strain rate stays uncorrected). docs/sph.md, "The dust".
  InterfaceCorrection interface_gradient_correction = InterfaceCorrection::off;
  /// With gradient_correction off: the continuity equation of a strength particle in a surface
  /// layer takes the divergence corrected for the empty part of its support, tr(L M_all^-1)
  /// with M_all the moment over every neighbour (exact for a linear velocity field at a free
  /// surface, Eq. 1's where another material fills the support, between the two where it does
  /// in part; blended to Eq. 1's inside, `surface_moment` in surface_correction.hpp), while the
  /// deviatoric strain rate stays Eq. 1's. Uncorrected, a particle whose
  /// kernel is cut by a face (M_nn ~ 0.5 against ~ 0.8 along it) reads an isochoric flow as a
  /// dilatation and goes into hydrostatic tension (docs/sph.md, "The end faces").
  bool divergence_correction = false;
  /// The momentum (and energy) equation of a strength material's pairs of its own material in
  /// the corrected form of Bonet & Lok 1999, m_b (sigma_a L_a^T / rho_a^2 + sigma_b L_b^T /
  /// rho_b^2) grad W, L = M^-1 of the same surface-layer moment as the divergence correction
  /// (identity inside and where the products fill the support; pairs across materials keep Eq.
  /// 1's). Still antisymmetric per pair: momentum is conserved. Eq. 1's sums at a free face
  /// carry only M_tt of the hoop stress' curvature force (docs/sph.md, "The hoop force").
  bool momentum_correction = false;
  /// `momentum correction floor`: the least eigenvalue of the surface moment the momentum
  /// correction inverts (L <= 1 / floor). Default 0.75, the colliding rubber rings' limit (they
  /// tore at 0.6); the steel rings' 0.6 (docs/sph.md, "The surface strain rate").
  double momentum_correction_floor = 0.75;
  /// With the divergence and momentum corrections: the strain rate (the whole velocity gradient
  /// the material update reads) of a strength particle in a surface layer. `uncorrected`: Eq.
  /// 1's, which a cut support reads at its kernel moment (along a face ~0.8 of the motion's
  /// rate, across it ~0.5, and less as the thinning wall falls inside one support);
  /// `momentum correction`: Eq. 1's times the momentum correction's L (M_s^-1 with M_s's
  /// eigenvalues raised to momentum_correction_floor), the rate whose power the corrected energy
  /// equation books.
  /// docs/sph.md, "The surface strain rate".
  SurfaceStrainRate surface_strain_rate = SurfaceStrainRate::uncorrected;
  /// Verlet skin of the neighbour candidates, as a fraction of the largest kernel support: the
  /// candidate lists (and ghosts) are rebuilt only when a particle has moved (plus grown its h)
  /// by more than half the skin; 0 rebuilds every step. The neighbours are the same either way.
  double neighbour_skin = 0.15;
  /// Load balance of a distributed run: the work of one neighbour candidate of a particle with
  /// strength, in units of a fluid particle's (a particle weighs 1 + this x its candidates).
  /// Default 1.5, from perf on the default 1:1 ring (docs/sph.md, "Distributed runs": Load
  /// balance): the steel's solid sums, artificial stress and return mapping cost 1.47 times a
  /// product's work per candidate.
  double strength_cost_weight = 1.5;
  /// Apply the artificial stress (Gray et al. 2001) between particles of different materials
  /// too (the study's SPH: every pair); false: within each material only (docs/sph.md, "The
  /// dust: what fails and why").
  bool artificial_stress_across_materials = true;
  /// A fluid's density from the particles' arrangement, rho_a = m_a sum_b W_ab over every
  /// neighbour and itself (the number density of Hu & Adams 2006, which fills a kernel that
  /// reaches into another material), instead of the continuity equation of Eq. 1 (docs/sph.md,
  /// "The gas"). Strength materials keep the continuity equation.
  bool fluid_summation_density = false;
  /// Pairs of particles of two materials in the volume form (sigma_a + sigma_b) / (rho_a rho_b)
  /// instead of Eq. 1's sigma_a / rho_a^2 + sigma_b / rho_b^2, with the energy equation of that
  /// form: the work across the interface then follows each side's own volume change
  /// (docs/sph.md, "The gas").
  bool interface_volume_form = false;
  /// Pairs of two materials exchange only pressure, -max(p, 0) I on each side, not the
  /// strength material's full stress (docs/sph.md, "The gas").
  bool interface_pressure_contact = false;
  /// The specific internal energy from the work the pair forces actually did in the kicks (the
  /// compatible energy equation: total energy conserved to round-off, docs/sph.md "The
  /// compatible energy equation"), or from Eq. 1's energy rate with the trapezoidal rule (its
  /// error first order in dt, 1 % in the 1:1 ring at CFL 0.3).
  bool compatible_energy = true;
};

/// h / (m / rho)^(1/dim) of a material's particles: its own factor, or the case's.
inline double smoothing_factor_of(const MaterialNumerics& numerics,
                                  const SimulationSettings& settings) {
  return numerics.smoothing_factor > 0 ? numerics.smoothing_factor : settings.smoothing_factor;
}

/// Where the time step came from (reported in the progress output).
struct TimeStepLimit {
  double dt = 0;
  std::uint64_t particle = 0;  ///< global id of the particle that limits it
  bool by_acceleration = false;
};

/// Energy bookkeeping for the conservation check.
struct EnergyBalance {
  double kinetic = 0;         ///< [J] active particles
  double internal = 0;        ///< [J] active particles
  double removed = 0;         ///< energy carried out by removed particles [J]
  double external_work = 0;   ///< work of the prescribed surface pressure [J]
  double hourglass_work = 0;  ///< work of the bonds' hourglass control on the particles [J]
  double total() const { return kinetic + internal + removed - external_work - hourglass_work; }
};

/// The state of a particle at the step it failed (D reached D_c, Eq. 15), recorded once, at
/// that event, by the material update (failures.csv; docs/sph.md "The dust: what fails and
/// why"). Plain arrays (3D, padded) so that the record is copied as bytes (checkpoints, gathers).
struct FailureRecord {
  std::uint64_t id = 0;  ///< global id
  int material = 0;      ///< index into the scene's materials (its damage model named the cause)
  Role role = Role::other;
  double time = 0;                           ///< end of the failing step [s]
  std::array<double, 3> position{};          ///< at failure [m]
  std::array<double, 3> initial_position{};  ///< where the scene put it [m]
  double triaxiality = 0;        ///< eta = sigma_m / sigma_eq at which D reached D_c (Eq. 17)
  double equivalent_stress = 0;  ///< sigma_eq of the failing step, before the failure rule [Pa]
  double pressure = 0;  ///< EOS pressure the damage model saw, -eta sigma_eq (before errata 9) [Pa]
  double plastic_strain = 0;       ///< eps_p [-]
  double plastic_strain_rate = 0;  ///< d eps_p / dt of the failing step [1/s]
  double temperature = 0;          ///< [K]
  double density = 0;              ///< [kg/m^3]
  double specific_energy = 0;      ///< specific internal energy the EOS saw [J/kg]
  /// Cauchy stress at the start of the failing step, the last one the intact particle carried
  /// (xx, yy, zz, xy, xz, yz) [Pa]
  std::array<double, 6> last_stress{};
  /// 1: a bonded particle cut out of its body (F inverted or compressed below a stretch of 0.2,
  /// or its bonds no longer spanning the space; sph/total_lagrangian.hpp), not by its damage
  std::uint8_t torn = 0;
  int product_neighbours = 0;  ///< neighbours of role explosive within the support (mixing)
  int neighbours = 0;          ///< all neighbours within the support
};

/// Raised on NaN, negative density or a collapsing time step: names step, time and particle.
class NumericalBlowUp : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <int dim>
class Simulation {
 public:
  Simulation(Particles<dim> particles, std::vector<std::unique_ptr<Material>> materials,
             std::vector<MaterialNumerics> numerics, Boundaries<dim> boundaries,
             SimulationSettings settings);

  /// Runs this Simulation as one rank's part of a distributed run (sph/parallel/, docs/sph.md
  /// "Distributed runs"): its particles are the rank's share, the decomposition (not owned)
  /// migrates them and supplies the other ranks' particles as ghosts. Call before initialise().
  void distribute(DomainDecomposition<dim>* decomposition);
  /// Initial stress from the EOS and the first accelerations; call once before step().
  void initialise();
  /// Stable time step (CFL on sound speed and viscosity, and sqrt(h/|a|)).
  TimeStepLimit time_step() const;
  /// Advances by dt.
  void step(double dt);

  double time() const { return time_; }
  long steps() const { return steps_; }
  const Particles<dim>& particles() const { return p_; }
  Particles<dim>& particles() { return p_; }
  const std::vector<std::unique_ptr<Material>>& materials() const { return materials_; }
  const NeighbourSearch<dim>& neighbours() const { return search_; }
  /// The ranks' decomposition of a distributed run, null on one rank.
  const DomainDecomposition<dim>* decomposition() const { return decomposition_; }
  const SimulationSettings& settings() const { return settings_; }
  EnergyBalance energy() const;
  /// Sorts the real particles by cell (locality) at the next rebuild of the neighbour
  /// candidates (a sort invalidates them); call between steps.
  void sort_by_cell();

  /// Wall time spent per part [s]: neighbour search, rates + forces, material update, other.
  struct Profile {
    double neighbours = 0, pair_loops = 0, material = 0, other = 0;
    long neighbour_builds = 0;  ///< candidate-list rebuilds (the other steps reuse them)
    /// Sum over the steps of the active real particles (of this rank): the work done, which
    /// falls below particles x steps once products leave the domain.
    double particle_steps = 0;
  };
  const Profile& profile() const { return profile_; }

  /// Pair forces on the real particles of role `on` from their neighbours of role `from` [N]:
  /// the momentum equation's pair terms (Eq. 1, with the viscosity and the artificial stress)
  /// over those pairs only, on the state of the last force evaluation; zero for the other
  /// particles. Pair by pair they are equal and opposite: the momentum one material gives the
  /// other (the recorded bore loading, docs/sph.md).
  std::vector<Vec<dim>> pair_forces(Role from, Role on) const;

  /// The failures of this rank's particles so far, in the order they happened (a particle
  /// that migrates later stays in the list of the rank where it failed).
  const std::vector<FailureRecord>& failures() const { return failures_; }
  /// The failed particles that cut bonds (sph/crack_surface.hpp), as of the last step.
  const CrackSurface<dim>& cracks() const { return cracks_; }

  /// Saves or restores the state the next steps depend on (sph/checkpoint.cpp).
  void transfer(Archive& archive);

 private:
  double max_smoothing_length() const;
  /// Reach of the ghosts [m]: h may grow within the step, and they are kept while the candidate
  /// lists are (their particles move less than skin / 2 meanwhile), hence the skin on top.
  double ghost_reach(double skin) const;
  /// First boundary ghost (periodic image, wall mirror): after the other ranks' particles.
  std::size_t first_boundary_ghost() const;
  /// Reorders the real particles by the cells of the last build (drops the ghosts).
  void permute_by_cell();
  /// New ghosts and candidate lists (skin from settings_.neighbour_skin).
  void rebuild_neighbours();
  /// Sets uniform_fluid_ from the candidate lists (which contain the neighbours until the next
  /// rebuild).
  void flag_uniform_fluids();
  /// Neighbours at the current positions, and their kernel gradients (pair_gradient_).
  void select_neighbours(bool stored_smoothing = false);
  /// Ghosts of the particles within the largest support (plus 2 skin) of a boundary.
  void make_ghosts(double skin);
  /// Appends the image x_g = map x_a + offset of particle a (itself real or a ghost).
  void add_ghost(std::size_t a, const Tensor3& map, const Vec<dim>& offset);
  /// Ghost fields from their real particles; positions from the stored maps.
  void refresh_ghosts(GhostUpdate changed);
  void flag_artificial_stress();
  /// Marks the intact particles of total-Lagrangian materials as bonded (initialise).
  void flag_bonded();
  /// The bonds of the current neighbour lists (no-op without total-Lagrangian materials).
  void build_bonds();
  /// Sets the bond stress P K^-T of bonded particle a from its stress, F and K^-1 (initialise
  /// and the material update).
  void set_bond_stress(std::size_t a);
  void compute_rates();
  /// The stress particle b exerts in Eq. 1's pair terms: its Cauchy stress, or for a bonded
  /// particle, whose pairs there are never bonds (the products, failed particles, wall mirrors),
  /// only its compression -max(p, 0) I: contact pushes, the bonds alone carry tension.
  Tensor3 contact_stress(std::size_t b) const;
  /// The rates of bonded particle a: F, L and rho from the bonds, the energy rate with the
  /// other pairs' terms (`others`: the lists without the bonds).
  void bonded_rates(const PairInputs<dim>& in, const PairInputs<dim>& others, std::size_t a);
  /// The rates loop's sums of particle a over the neighbours [begin, end) of `in`: all of them,
  /// or the kinematic ones only with the compatible energy equation.
  RateSums<dim> rates_of(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                         std::size_t end, bool strength) const;
  void update_materials(double dt);
  void compute_forces();
  /// The per-particle inputs of the forces loop (sigma / rho^2 and its variants, the
  /// artificial-stress flags, the viscosity coefficients), which the pair work reads too.
  void prepare_force_inputs();
  /// Eq. 1's momentum rate of particle a from the neighbours [begin, end) of `in`'s list:
  /// S_a sum_b m_b grad W + sum_b m_b (S_b - Pi_ab I) grad W, plus the artificial stress
  /// (`uniform_fluid`: the bulk products' shorter sums). The forces loop and pair_forces.
  Vec<dim> pair_acceleration(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                             std::size_t end, bool uniform_fluid) const;
  /// Appends particle a's FailureRecord: called in the material update at the step a failed,
  /// with that step's seam output, before a's stress is overwritten.
  void record_failure(std::size_t a, const StressUpdate& update);
  /// The acceleration of particle a by the loads of the boundaries (the surface pressure, the
  /// body acceleration) at the current time and position [m/s^2].
  Vec<dim> load_acceleration(std::size_t a) const;
  bool has_loads() const;
  /// Adds load_acceleration to every active particle's acceleration.
  void apply_loads();
  /// The work of the loads over a half kick [J].
  double load_work(double half_dt) const;
  /// The work of the bonds' hourglass control over a half kick [J].
  double hourglass_work(double half_dt) const;
  /// The work over one half kick v -> v + half_dt a of the part(a) of each particle's
  /// acceleration, with the velocity's mean over it: exactly the kinetic energy that part alone
  /// would give (velocity Verlet) [J].
  template <class Acceleration>
  double half_kick_work(double half_dt, Acceleration&& part) const;
  /// Periodic wrap of the positions; particles outside the domain box are removed.
  void wrap_and_remove_escaped();
  void check_state() const;
  /// The per-particle viscosity coefficients (ghosts included) the pair sums read.
  void refresh_viscosity_coefficients();
  /// Views of the arrays the vectorised pair sums read.
  PairInputs<dim> pair_inputs() const;

  Particles<dim> p_;
  std::vector<std::unique_ptr<Material>> materials_;
  std::vector<MaterialNumerics> numerics_;
  Boundaries<dim> boundaries_;
  SimulationSettings settings_;
  Kernel<dim> kernel_;
  NeighbourSearch<dim> search_;
  std::vector<double> max_mu_;  ///< per real particle, from the rates loop
  /// m_a sum_b W_ab of the fluids at the new positions (fluid_summation_density) [kg/m^3]
  std::vector<double> summation_density_;
  /// max(p, 0) / rho^2 per particle (ghosts included) for interface_pressure_contact
  std::vector<double> contact_pressure_over_rho2_;
  /// the other materials' pair power sum m_b (v_b - v_a) . grad W / rho^2 of the rates
  /// (interface_pressure_contact), for the trapezoidal correction
  std::vector<double> other_power_;
  void compute_summation_density();
  /// delta h c lap(rho) of particle a's material (0 where its density diffusion is off)
  double density_diffusion(std::size_t a, double density_laplacian) const;
  /// How a particle's velocity gradient is corrected for a truncated support: not at all,
  /// fully (strain rate and continuity, M^-1), in the continuity equation's divergence only
  /// (M^-1), or there for the support's empty part only (the moment over every neighbour,
  /// `divergence correction`).
  enum class RateCorrection { none, full, divergence, vacuum };
  /// The momentum correction of particle a after its rates loop: its kernel_correction L
  /// (settings_.momentum_correction; its stress power: momentum_correction_power)
  void correct_momentum(std::size_t a, const RateSums<dim>& s);
  /// The velocity gradient the material update of a strength particle reads where its
  /// continuity equation takes a corrected divergence (settings_.surface_strain_rate; needs
  /// its kernel_correction computed first).
  Eigen::Matrix<double, dim, dim, Eigen::RowMajor> surface_strain_rate(
      std::size_t a, const Eigen::Matrix<double, dim, dim, Eigen::RowMajor>& uncorrected,
      RateCorrection correction) const;
  RateCorrection rate_correction(bool strength, int other_material_neighbours) const;
  /// -max(p_a, 0) times the other materials' pair power (interface_pressure_contact), which it
  /// keeps for the trapezoidal correction; 0 otherwise
  double interface_power(std::size_t a, double other_power);
  /// The compatible energy equation (settings_.compatible_energy), after the first half kick of
  /// a step: each particle's share of the work the last forces did over the two half kicks that
  /// applied them (the previous step's second, this step's first), added to its energy. The
  /// kick loop has set work_velocity_ (the particles' mean velocity over those two half kicks)
  /// and viscosity_velocity_ (the velocities the forces' viscosity read).
  void add_pair_work(double dt);
  /// The specific work rate of the pair forces of the last force evaluation on particle a when
  /// the particles move at `in.velocity` [W/kg] (add_pair_work).
  double pair_work_rate(const PairInputs<dim>& in, const PairInputs<dim>& others,
                        std::size_t a) const;
  /// The stress power's extra part of a particle under the momentum correction: its own
  /// material's pairs read grad W as L^T grad W (L its kernel_correction), (own L - own) / rho^2
  /// with own = RateSums::own_weighted.
  Tensor3 momentum_correction_power(std::size_t a, const RateSums<dim>& s) const;
  /// Eq. 1's energy rate of particle a from its rates loop's sums with the stress sigma (the
  /// particle's own, or its contact stress over the bonds' other pairs): sigma : power +
  /// heating, and the interface pressure's share over `other_work`.
  double pair_energy_rate(std::size_t a, const Tensor3& sigma, const Tensor3& power, double heating,
                          double other_work) const;
  /// sum_b m_b (v_b - v_a) (x) grad_a W_ab / rho_a^2 per real particle (rates loop): the energy
  /// rate is sigma : this; kept to correct e with the end-of-step stress.
  std::vector<Tensor3> stress_power_;
  /// Per neighbour-list entry: (dW/dr)/r at h_ab, from the neighbour selection, shared by the
  /// rates and the forces loops.
  std::vector<float> pair_gradient_;
  std::vector<double> volume_;             ///< m / rho per particle at the start of the rates loop
  std::vector<Tensor3> stress_over_rho2_;  ///< sigma / rho^2 per particle (forces loop)
  /// sigma L^T / rho^2 per particle with L its kernel_correction (forces loop, momentum
  /// correction only)
  std::vector<Tensor3> corrected_stress_over_rho2_;
  /// R L^T per particle (both pair loops, momentum correction only)
  std::vector<Tensor3> corrected_artificial_stress_;
  std::vector<double> has_artificial_stress_;  ///< 1 where R != 0, else 0 (pair loops)
  std::vector<double> pressure_over_rho2_;     ///< p / rho^2 per particle (forces loop)
  /// Per real particle: a fluid without artificial stress whose neighbour candidates are all
  /// of its own material (the pair loops take the uniform-fluid sums); set at each
  /// rebuild.
  std::vector<std::uint8_t> uniform_fluid_;
  std::vector<double> viscosity_linear_, viscosity_quadratic_;  ///< alpha, beta per particle
  /// 1 where the particle's material reconstructs its viscosity, else 0 (per slot; empty when
  /// no material does: reconstructs_viscosity_)
  std::vector<double> viscosity_reconstruction_;
  bool reconstructs_viscosity_ = false;    ///< some material has the viscosity reconstruction
  std::vector<Tensor3> ghost_reflection_;  ///< per ghost: the orthogonal map Q applied (walls)
  std::vector<Vec<dim>> ghost_offset_;     ///< per ghost: x_ghost = Q x_real + offset
  bool sort_pending_ = false;
  DomainDecomposition<dim>* decomposition_ = nullptr;  ///< distributed runs only
  std::vector<double> cost_;  ///< per real particle: its load-balance weight (rebuild_neighbours)
  double time_ = 0;
  long steps_ = 0;
  double removed_energy_ = 0, external_work_ = 0;
  Profile profile_;
  std::vector<FailureRecord> failures_;  ///< of this rank, in the order of failure
  // Total-Lagrangian bonds (sph/total_lagrangian.hpp); all empty without such a material.
  bool has_bonds_ = false;  ///< some material is total-Lagrangian
  BondNetwork<dim> bonds_;
  CrackSurface<dim> cracks_;              ///< the failed particles that cut bonds
  std::vector<double> crack_cut_radius_;  ///< per material (MaterialNumerics::crack_cut_radius)
  bool has_cuts_ = false;                 ///< some material's crack cut radius is > 0
  std::vector<std::uint8_t> torn_;        ///< per real particle: F inverted or K singular
  /// Per real particle, from the forces loop; kept to the next step's first half kick (its work)
  std::vector<Vec<dim>> hourglass_acceleration_;
  double hourglass_work_ = 0;  ///< [J] EnergyBalance::hourglass_work
  /// The compatible energy equation's (settings_.compatible_energy): the last step's dt [s],
  /// and per particle (ghosts included) the work velocity and the velocity the last forces'
  /// viscosity read (add_pair_work) [m/s]
  double previous_dt_ = 0;
  /// The bonds were rebuilt after the last material update (a particle failed in it), with its
  /// h; else they are those of the last selection (a restart rebuilds them as they were)
  bool bonds_after_update_ = false;
  std::vector<Vec<dim>> work_velocity_, viscosity_velocity_;
};

}  // namespace ringfrag::sph
