#include "sph/simulation.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "sph/parallel/domain_decomposition.hpp"
#include "sph/surface_correction.hpp"

namespace ringfrag::sph {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The spacing of a particle of volume V in dim dimensions, V^(1/dim) (cbrt and sqrt cost a
/// fraction of pow, which took 3 % of a ring run).
template <int dim>
double spacing_of(double volume) {
  if constexpr (dim == 3) return std::cbrt(volume);
  if constexpr (dim == 2) return std::sqrt(volume);
  return volume;
}

/// The dim x dim block of a 3x3 tensor times a vector.
template <int dim>
Vec<dim> apply(const Tensor3& t, const Vec<dim>& v) {
  return t.template topLeftCorner<dim, dim>() * v;
}

/// The pressure a contact transmits, max(p, 0) with p = -tr(sigma) / 3: a contact can push but
/// not pull (the bonded particles' other pairs, the interface's pressure traction).
double contact_pressure(const Tensor3& stress) { return std::max(-stress.trace() / 3.0, 0.0); }

/// R_a of Gray, Monaghan & Swift 2001: -eps sigma'_i / rho^2 for the tensile principal stresses.
Tensor3 artificial_stress_of(const Tensor3& stress, double density, double epsilon) {
  Eigen::SelfAdjointEigenSolver<Tensor3> eigen(stress);
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (eigen.eigenvalues()[i] > 0) r[i] = -epsilon * eigen.eigenvalues()[i] / (density * density);
  }
  return eigen.eigenvectors() * r.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace

template <int dim>
Simulation<dim>::Simulation(Particles<dim> particles,
                            std::vector<std::unique_ptr<Material>> materials,
                            std::vector<MaterialNumerics> numerics, Boundaries<dim> boundaries,
                            SimulationSettings settings)
    : p_(std::move(particles)),
      materials_(std::move(materials)),
      numerics_(std::move(numerics)),
      boundaries_(std::move(boundaries)),
      settings_(settings),
      kernel_(settings.kernel) {
  if (numerics_.size() != materials_.size()) {
    throw std::invalid_argument("Simulation: one MaterialNumerics per material needed");
  }
  if (!(settings_.particle_spacing > 0)) {
    throw std::invalid_argument("Simulation: particle spacing must be positive");
  }
  for (std::size_t m = 0; m < materials_.size(); ++m) {
    if (!numerics_[m].total_lagrangian) continue;
    if (!materials_[m]->hardening()) {
      throw std::invalid_argument("Simulation: material " + materials_[m]->name() +
                                  ": the total-Lagrangian formulation is for strength materials");
    }
    if (!boundaries_.periodic.empty()) {
      throw std::invalid_argument(
          "Simulation: total-Lagrangian bonds across periodic boundaries are not supported");
    }
    has_bonds_ = true;
  }
  p_.ghosts_carry_bonds = has_bonds_;
  for (const MaterialNumerics& n : numerics_) {
    crack_cut_radius_.push_back(n.crack_cut_radius);
    has_cuts_ = has_cuts_ || n.crack_cut_radius > 0;
    reconstructs_viscosity_ = reconstructs_viscosity_ || n.viscosity_reconstruction;
  }
  if (reconstructs_viscosity_ && !settings_.compatible_energy) {
    throw std::invalid_argument(
        "Simulation: the viscosity reconstruction needs the compatible energy equation (the "
        "trapezoidal one's rates loop would read the velocity gradients it writes)");
  }
  p_.ghosts_carry_velocity_gradient = reconstructs_viscosity_;
}

template <int dim>
void Simulation<dim>::distribute(DomainDecomposition<dim>* decomposition) {
  const bool distributed = decomposition && decomposition->ranks().distributed();
  if (distributed && has_cuts_) {
    throw std::invalid_argument(
        "Simulation: `crack cut radius` > 0 runs on one MPI rank only (the crack surface is not "
        "yet exchanged between ranks; docs/sph.md \"Total-Lagrangian steel\")");
  }
  if (distributed && !boundaries_.periodic.empty()) {
    throw std::invalid_argument(
        "Simulation: periodic boundaries are not supported on more than one MPI rank (no scene "
        "uses them; run this case on one rank)");
  }
  decomposition_ = decomposition;
}

template <int dim>
void Simulation<dim>::initialise() {
  // Initial stress: the EOS pressure of the initial state (no deviatoric stress).
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    const EosState s =
        materials_[p_.material[a]]->eos().evaluate(p_.density[a], p_.specific_energy[a]);
    const bool burning = materials_[p_.material[a]]->burn() != nullptr;
    p_.pressure[a] = burning ? 0.0 : s.pressure;
    p_.sound_speed[a] = s.sound_speed;
    p_.stress[a] = -p_.pressure[a] * Tensor3::Identity();
  }
  max_mu_.assign(p_.n_real, 0.0);
  flag_bonded();
  rebuild_neighbours();
  select_neighbours();
  build_bonds();
  if (has_bonds_) {
    for (std::size_t a = 0; a < p_.n_real; ++a) set_bond_stress(a);
    refresh_ghosts(GhostUpdate::state);
  }
  compute_forces();
  apply_loads();
}

template <int dim>
void Simulation<dim>::flag_bonded() {
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    p_.bonded[a] =
        numerics_[p_.material[a]].total_lagrangian && p_.active[a] && !p_.history[a].failed;
  }
}

template <int dim>
void Simulation<dim>::build_bonds() {
  if (!has_bonds_) return;
  if (has_cuts_) cracks_.rebuild(p_, crack_cut_radius_);
  bonds_.build(p_, search_, pair_gradient_.data(), first_boundary_ghost(), kernel_, &cracks_);
}

template <int dim>
void Simulation<dim>::set_bond_stress(std::size_t a) {
  if (!p_.bonded[a]) {
    p_.bond_stress[a].setZero();
    p_.deformation_gradient[a].setIdentity();
    p_.bond_reach[a] = 0;
    return;
  }
  p_.bond_stress[a] =
      bond_stress_of(p_.stress[a], p_.deformation_gradient[a], bonds_.correction_inverse(a));
}

template <int dim>
TimeStepLimit Simulation<dim>::time_step() const {
  TimeStepLimit limit;
  limit.dt = INFINITY;
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    if (!p_.active[a]) continue;
    const MaterialNumerics& n = numerics_[p_.material[a]];
    const double c = p_.sound_speed[a];
    double h = p_.smoothing_length[a];
    if (p_.bonded[a]) {  // bonds compressed to lambda_min of their length: h0 lambda_min
      h = std::min(h,
                   p_.reference_smoothing_length[a] * smallest_stretch(p_.deformation_gradient[a]));
    }
    // Monaghan 1992: dt = CFL h / (c + 1.2 (alpha c + beta max|mu|)).
    const double signal = c + 1.2 * (n.viscosity_linear * c + n.viscosity_quadratic * max_mu_[a]);
    const double dt_sound = settings_.cfl * h / std::max(signal, 1e-30);
    const double acc = p_.acceleration[a].norm();
    const double dt_force = acc > 0 ? 0.25 * std::sqrt(h / acc) : INFINITY;
    const double dt = std::min(dt_sound, dt_force);
    if (dt < limit.dt) limit = {dt, p_.id[a], dt_force < dt_sound};
  }
  if (decomposition_) {  // the smallest over the ranks; the tag names its particle
    std::uint64_t tag = 2 * limit.particle + (limit.by_acceleration ? 1 : 0);
    decomposition_->ranks().min_with_tag(limit.dt, tag);
    limit.particle = tag / 2;
    limit.by_acceleration = tag % 2 == 1;
  }
  limit.dt = std::min(limit.dt, settings_.max_time_step);
  return limit;
}

template <int dim>
void Simulation<dim>::step(double dt) {
  if (!(dt >= settings_.min_time_step) || !std::isfinite(dt)) {
    std::ostringstream m;
    m << "time step " << dt << " s below the floor " << settings_.min_time_step << " s at step "
      << steps_ << ", t = " << time_ << " s";
    throw NumericalBlowUp(m.str());
  }
  auto start = Clock::now();
  external_work_ += load_work(0.5 * dt);  // over the first half kick
  hourglass_work_ += hourglass_work(0.5 * dt);
  const std::size_t n = p_.n_real;
  long active = 0;
  const bool compatible = settings_.compatible_energy;
  const bool after_forces = viscosity_velocity_.size() == n;  // empty before the first step
  if (compatible) {
    resize_keeping(work_velocity_, p_.size());
    resize_keeping(viscosity_velocity_, p_.size());
  }
  const double previous = previous_dt_, mean_dt = 0.5 * (previous_dt_ + dt);
#pragma omp parallel for reduction(+ : active)
  for (std::size_t a = 0; a < n; ++a) {
    active += p_.active[a] != 0;
    const Vec<dim> start = p_.velocity[a];
    const bool moves = p_.active[a] && !p_.fixed[a];
    if (moves) p_.velocity[a] += 0.5 * dt * p_.acceleration[a];  // 1. kick
    if (compatible) {  // the last forces acted from v^{n-1/2} over v^n to v^{n+1/2}
      if (!(moves && after_forces)) viscosity_velocity_[a] = start;
      const Vec<dim> half = viscosity_velocity_[a];
      work_velocity_[a] =
          (0.25 * previous * (half + start) + 0.25 * dt * (start + p_.velocity[a])) / mean_dt;
    }
  }
  if (compatible) {
    profile_.other += seconds_since(start);
    start = Clock::now();
    add_pair_work(dt);
    profile_.pair_loops += seconds_since(start);
    start = Clock::now();
  }
#pragma omp parallel for
  for (std::size_t a = 0; a < n; ++a) {
    if (p_.active[a] && !p_.fixed[a]) p_.position[a] += dt * p_.velocity[a];  // 2. drift
  }
  previous_dt_ = dt;
  profile_.particle_steps += static_cast<double>(active);
  wrap_and_remove_escaped();
  time_ += dt;
  profile_.other += seconds_since(start);

  start = Clock::now();
  // 3. and 4.: new ghosts and candidate lists only when the skin no longer covers the motion.
  bool rebuild = search_.needs_rebuild(p_);
  if (decomposition_) rebuild = decomposition_->ranks().any(rebuild);
  if (rebuild) {
    if (sort_pending_) permute_by_cell();  // the lists are new anyway
    rebuild_neighbours();
  } else {
    refresh_ghosts(GhostUpdate::kinematics);
  }
  select_neighbours();  // also stores the pair kernel gradients for the rates and the forces
  build_bonds();
  compute_summation_density();
  profile_.neighbours += seconds_since(start);

  start = Clock::now();
  compute_rates();  // 5.
  profile_.pair_loops += seconds_since(start);

  start = Clock::now();
  const std::size_t failures_before = failures_.size();
  update_materials(dt);  // 6.
  refresh_ghosts(GhostUpdate::state);
  profile_.material += seconds_since(start);

  start = Clock::now();
  if (has_bonds_) {  // a particle that failed in this step has lost its bonds
    bool failed = failures_.size() != failures_before;
    if (decomposition_) failed = decomposition_->ranks().any(failed);
    if (failed) build_bonds();
    bonds_after_update_ = failed;
  }
  compute_forces();  // 7.
  apply_loads();
  profile_.pair_loops += seconds_since(start);

  start = Clock::now();
  external_work_ += load_work(0.5 * dt);  // over the second half kick
  hourglass_work_ += hourglass_work(0.5 * dt);
  // The velocities these forces' viscosity read, v^{n+1/2}, for the next step's pair work: kept
  // as they are, not recomputed from v^{n+1} (a ghost of another rank carries them to the bit).
  if (compatible) viscosity_velocity_.assign(p_.velocity.begin(), p_.velocity.begin() + p_.n_real);
#pragma omp parallel for
  for (std::size_t a = 0; a < p_.n_real; ++a) {  // (n_real changes when particles migrate)
    if (p_.active[a] && !p_.fixed[a]) p_.velocity[a] += 0.5 * dt * p_.acceleration[a];  // 8.
  }
  ++steps_;
  check_state();
  profile_.other += seconds_since(start);
}

template <int dim>
void Simulation<dim>::wrap_and_remove_escaped() {
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    if (!p_.active[a]) continue;
    for (const PeriodicAxis& axis : boundaries_.periodic) {
      const double length = axis.upper - axis.lower;
      double& x = p_.position[a][axis.axis];
      if (x < axis.lower) x += length;
      if (x >= axis.upper) x -= length;
    }
    const Vec<dim>& x = p_.position[a];
    const bool inside = (x.array() >= boundaries_.domain_lower.array()).all() &&
                        (x.array() <= boundaries_.domain_upper.array()).all();
    const bool products = p_.role[a] == Role::explosive;
    if (!inside || (products && boundaries_.out_of_reach &&
                    boundaries_.out_of_reach(x, p_.velocity[a], p_.sound_speed[a]))) {
      p_.active[a] = 0;
      removed_energy_ += p_.mass[a] * (0.5 * p_.velocity[a].squaredNorm() + p_.specific_energy[a]);
    }
  }
}

template <int dim>
double Simulation<dim>::max_smoothing_length() const {
  double h_max = 0;
  for (std::size_t a = 0; a < p_.n_real; ++a) h_max = std::max(h_max, p_.search_radius(a));
  return decomposition_ ? decomposition_->ranks().max(h_max) : h_max;
}

template <int dim>
double Simulation<dim>::ghost_reach(double skin) const {
  return 2.0 * settings_.max_smoothing_growth * max_smoothing_length() + 2.0 * skin;
}

template <int dim>
std::size_t Simulation<dim>::first_boundary_ghost() const {
  return p_.n_real + (decomposition_ ? decomposition_->remote_ghosts() : 0);
}

template <int dim>
void Simulation<dim>::rebuild_neighbours() {
  const double h_max = max_smoothing_length();  // over all ranks
  const double skin = settings_.neighbour_skin * 2.0 * h_max;
  p_.remove_ghosts();
  if (decomposition_) {  // migration, load balance, the other ranks' particles as ghosts
    cost_.resize(p_.n_real, 1.0);
    // Halo: every candidate b of a real particle a is within r_a + r_b + skin <= h_max + r_b +
    // skin of it at the build (r the search radius), and the candidates are fixed until the
    // next one: b goes to the ranks within r_b + h_max + skin.
    decomposition_->redistribute(p_, {&max_mu_, &cost_}, &cost_, h_max + skin);
  }
  make_ghosts(skin);
  // The cell edge from the largest h over all ranks: the candidates' order is then canonical.
  search_.build_candidates(p_, skin, h_max);
  flag_uniform_fluids();
  if (decomposition_) {
    for (std::size_t a = 0; a < p_.n_real; ++a) {
      // (the candidates: the selection, and so end(a), comes later in the step)
      const double candidates = static_cast<double>(search_.candidate_count(a));
      cost_[a] = 1.0 + candidates * (materials_[p_.material[a]]->hardening()
                                         ? settings_.strength_cost_weight
                                         : 1.0);
    }
  }
  ++profile_.neighbour_builds;
}

template <int dim>
void Simulation<dim>::flag_uniform_fluids() {
  uniform_fluid_.assign(p_.n_real, 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    const int material = p_.material[a];
    if (materials_[material]->hardening() || numerics_[material].artificial_stress > 0) continue;
    bool uniform = true;
    const std::uint32_t* candidate = search_.candidates_of(a);
    for (std::size_t c = 0; c < search_.candidate_count(a); ++c) {
      const std::size_t b = candidate[c];
      uniform = uniform && p_.material[b] == material;
    }
    uniform_fluid_[a] = uniform;
  }
}

template <int dim>
void Simulation<dim>::select_neighbours(bool stored_smoothing) {
  resize_discarding(pair_gradient_, search_.slot_count());  // rewritten below
  // The kernel gradient factor of each pair from the selection's r^2 and h_ab.
  float* factor = pair_gradient_.data();
  search_.select(
      p_,
      [&](std::size_t first, std::size_t end, const double* r2, const double* h) {
        kernel_.gradient_factors(end - first, r2, h, factor + first);
      },
      stored_smoothing);
}

template <int dim>
void Simulation<dim>::make_ghosts(double skin) {
  // The other ranks' particles (if any) come first, untransformed; their images are made here.
  const std::size_t remote = first_boundary_ghost() - p_.n_real;
  ghost_reflection_.assign(remote, Tensor3::Identity());
  ghost_offset_.assign(remote, Vec<dim>::Zero());
  const double support = ghost_reach(skin);
  for (const PeriodicAxis& axis : boundaries_.periodic) {
    const double length = axis.upper - axis.lower;
    const std::size_t count = p_.size();  // images of images make the corners in 2D/3D
    for (std::size_t a = 0; a < count; ++a) {
      if (!p_.active[a]) continue;
      const double x = p_.position[a][axis.axis];
      double shift = 0;
      if (x < axis.lower + support)
        shift = length;
      else if (x > axis.upper - support)
        shift = -length;
      if (shift == 0) continue;
      Vec<dim> offset = Vec<dim>::Zero();
      offset[axis.axis] = shift;
      add_ghost(a, Tensor3::Identity(), offset);
    }
  }
  for (const RigidWall& wall : boundaries_.walls) {
    const std::size_t count = p_.size();
    for (std::size_t a = 0; a < count; ++a) {
      if (!p_.active[a]) continue;
      const double distance = (p_.position[a][wall.axis] - wall.position) * wall.side;
      if (distance < 0 || distance > support) continue;
      Tensor3 mirror = Tensor3::Identity();
      mirror(wall.axis, wall.axis) = -1;
      Vec<dim> offset = Vec<dim>::Zero();
      offset[wall.axis] = 2.0 * wall.position;  // x -> 2 w - x along the axis
      add_ghost(a, mirror, offset);
    }
  }
  refresh_ghosts(GhostUpdate::everything);
}

template <int dim>
void Simulation<dim>::add_ghost(std::size_t a, const Tensor3& map, const Vec<dim>& offset) {
  const std::size_t g = p_.add_ghost(a);
  p_.ghost_source[g] = p_.ghost_source[a] >= 0 ? p_.ghost_source[a] : static_cast<int>(a);
  // x_g = Q x_a + o with x_a = Q_a x_source + o_a (a may itself be an image)
  const bool image = a >= p_.n_real;
  const Tensor3 q_a = image ? ghost_reflection_[a - p_.n_real] : Tensor3::Identity();
  const Vec<dim> o_a = image ? ghost_offset_[a - p_.n_real] : Vec<dim>::Zero();
  ghost_reflection_.push_back(map * q_a);
  ghost_offset_.push_back(apply<dim>(map, o_a) + offset);
  p_.position[g] = apply<dim>(map, p_.position[a]) + offset;  // read by the later boundaries
}

template <int dim>
void Simulation<dim>::refresh_ghosts(GhostUpdate changed) {
  if (decomposition_) decomposition_->refresh(p_, changed);  // first: boundary ghosts copy them
  for (std::size_t g = first_boundary_ghost(); g < p_.size(); ++g) {
    const std::size_t s = static_cast<std::size_t>(p_.ghost_source[g]);
    const Tensor3& q = ghost_reflection_[g - p_.n_real];
    p_.copy(s, g);
    p_.position[g] = apply<dim>(q, p_.position[s]) + ghost_offset_[g - p_.n_real];
    p_.ghost_source[g] = static_cast<int>(s);
    p_.velocity[g] = apply<dim>(q, p_.velocity[s]);
    p_.stress[g] = q * p_.stress[s] * q.transpose();
    p_.artificial_stress[g] = q * p_.artificial_stress[s] * q.transpose();
    p_.kernel_correction[g] = q * p_.kernel_correction[s] * q.transpose();
    if (reconstructs_viscosity_) {  // the image's velocity field is Q v(Q^T x): L' = Q L Q^T
      p_.velocity_gradient[g] = q * p_.velocity_gradient[s] * q.transpose();
    }
    p_.surface_area[g] = 0;
  }
}

template <int dim>
void Simulation<dim>::compute_summation_density() {
  if (!settings_.fluid_summation_density) return;
  const std::size_t n = p_.n_real;
  summation_density_.assign(n, 0.0);  // 0: by the continuity equation
  const std::uint32_t* neighbour = search_.neighbour_data();
  const double* x = p_.position.data()->data();
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) {
    if (!p_.active[a] || materials_[p_.material[a]]->hardening()) continue;
    const double h_a = p_.smoothing_length[a];
    double number_density = kernel_.value(0.0, h_a);
    for (std::size_t k = search_.begin(a); k < search_.end(a); ++k) {
      const double h_ab = 0.5 * (h_a + p_.smoothing_length[neighbour[k]]);
      const double r2 = squared_distance<dim>(&x[dim * a], &x[dim * neighbour[k]]);
      number_density += kernel_.value(std::sqrt(r2), h_ab);
    }
    summation_density_[a] = p_.mass[a] * number_density;
  }
}

template <int dim>
void Simulation<dim>::flag_artificial_stress() {
  resize_discarding(has_artificial_stress_, p_.size());
#pragma omp parallel for
  for (std::size_t b = 0; b < p_.size(); ++b) {
    has_artificial_stress_[b] = p_.artificial_stress[b].squaredNorm() > 0 ? 1.0 : 0.0;
  }
  if (!settings_.momentum_correction) return;
  // The artificial stress' pairs read R L^T, as the stress' (its share of a pair stays the
  // same as in Eq. 1); heating and forces read the same array, so energy is conserved.
  resize_discarding(corrected_artificial_stress_, p_.size());
#pragma omp parallel for
  for (std::size_t b = 0; b < p_.size(); ++b) {
    corrected_artificial_stress_[b] = p_.artificial_stress[b] * p_.kernel_correction[b].transpose();
  }
}

template <int dim>
void Simulation<dim>::refresh_viscosity_coefficients() {
  const std::size_t size = p_.size();
  resize_discarding(viscosity_linear_, size);
  resize_discarding(viscosity_quadratic_, size);
  if (reconstructs_viscosity_) resize_discarding(viscosity_reconstruction_, size);
#pragma omp parallel for
  for (std::size_t b = 0; b < size; ++b) {
    const MaterialNumerics& n = numerics_[p_.material[b]];
    viscosity_linear_[b] = n.viscosity_linear;
    viscosity_quadratic_[b] = n.viscosity_quadratic;
    if (reconstructs_viscosity_) viscosity_reconstruction_[b] = n.viscosity_reconstruction;
  }
}

template <int dim>
PairInputs<dim> Simulation<dim>::pair_inputs() const {
  PairInputs<dim> in;
  in.position = p_.position.data()->data();
  in.velocity = p_.velocity.data()->data();
  in.mass = p_.mass.data();
  in.density = p_.density.data();
  in.smoothing_length = p_.smoothing_length.data();
  in.sound_speed = p_.sound_speed.data();
  in.volume = volume_.data();
  in.viscosity_linear = viscosity_linear_.data();
  in.viscosity_quadratic = viscosity_quadratic_.data();
  if (reconstructs_viscosity_) {
    in.viscosity_reconstruction = viscosity_reconstruction_.data();
    in.velocity_gradient = p_.velocity_gradient.data()->data();
  }
  in.material = p_.material.data();
  in.artificial_stress_flag = has_artificial_stress_.data();
  in.stress_over_rho2 = stress_over_rho2_.empty() ? nullptr : stress_over_rho2_.data()->data();
  in.pressure_over_rho2 = pressure_over_rho2_.data();
  in.artificial_stress = settings_.momentum_correction && !corrected_artificial_stress_.empty()
                             ? corrected_artificial_stress_.data()->data()
                             : p_.artificial_stress.data()->data();
  in.kernel = settings_.kernel;
  in.particle_spacing = settings_.particle_spacing;
  in.artificial_stress_across_materials = settings_.artificial_stress_across_materials ? 1.0 : 0.0;
  in.interface_volume_form = settings_.interface_volume_form;
  in.interface_pressure_contact = settings_.interface_pressure_contact;
  in.contact_pressure_over_rho2 = contact_pressure_over_rho2_.data();
  if (settings_.momentum_correction && !corrected_stress_over_rho2_.empty()) {
    in.corrected_stress_over_rho2 = corrected_stress_over_rho2_.data()->data();
  }
  in.neighbour = search_.neighbour_data();
  in.gradient_factor = pair_gradient_.data();
  return in;
}

template <int dim>
void Simulation<dim>::compute_rates() {
  const std::size_t n = p_.n_real;
  flag_artificial_stress();
  resize_discarding(volume_, p_.size());
#pragma omp parallel for
  for (std::size_t b = 0; b < p_.size(); ++b) volume_[b] = p_.mass[b] / p_.density[b];
  refresh_viscosity_coefficients();
  PairInputs<dim> in = pair_inputs();
  // This loop writes the velocity gradients, and its kinematic sums read no Pi_ab.
  in.velocity_gradient = nullptr;
  in.viscosity_reconstruction = nullptr;
  max_mu_.assign(n, 0.0);
  resize_keeping(stress_power_, n);
  const PairInputs<dim> others = bonds_.others(in);
  torn_.assign(n, 0);
  if (settings_.interface_pressure_contact) other_power_.assign(n, 0.0);
  // The compatible energy equation takes the energy from the work pass (add_pair_work)
  const bool energy = !settings_.compatible_energy;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) {
    if (!p_.active[a]) continue;
    if (p_.bonded[a]) {
      bonded_rates(in, others, a);
      continue;
    }
    // Velocity gradient from the neighbours of the same material, corrected for a truncated
    // kernel support (Randles & Libersky 1996): L = [sum V_b (v_b - v_a) (x) grad W] M^-1 with
    // M = sum V_b (x_b - x_a) (x) grad W. Neighbours of another material (steel next to the
    // products) exchange momentum and energy but do not enter the strain rate: across the
    // interface the velocity field is not smooth, and the products' motion would strain the steel.
    // A fluid (no strength) needs only the divergence: its update uses no deviatoric rate.
    const bool strength = materials_[p_.material[a]]->hardening() != nullptr;
    const std::size_t begin = search_.begin(a), end = search_.end(a);
    const RateSums<dim> s = rates_of(in, a, begin, end, strength);
    double heating = s.viscous_heating;
    if (energy && (has_artificial_stress_[a] != 0 || s.artificial_stress_neighbours > 0)) {
      heating += artificial_stress_heating<dim>(in, a, begin, end);
    }
    using Block = Eigen::Matrix<double, dim, dim, Eigen::RowMajor>;
    const Block velocity_sum = Eigen::Map<const Block>(&s.velocity_sum[0][0]);
    const Block moment = Eigen::Map<const Block>(&s.moment[0][0]);
    const Block weighted = Eigen::Map<const Block>(&s.weighted[0][0]);
    Tensor3 gradient = Tensor3::Zero();
    // The correction is for strength materials (their free surfaces carry the fracture), and
    // only where M is a mild distortion of the identity (interior ~ 1, half-space ~ 0.5). In the
    // expanding products an anisotropic M amplified noise until the particles blew up (1:1
    // ring, t = 16.7 us, at the products' free front below the ring).
    const RateCorrection correction = rate_correction(strength, s.other_material_neighbours);
    // The empty part of the support only: the moment over every neighbour (docs/sph.md, "The
    // end faces").
    const Block support = correction == RateCorrection::vacuum
                              ? surface_moment<dim>(Eigen::Map<const Block>(&s.filled_moment[0][0]))
                              : moment;
    const double det = support.determinant();
    if (!strength) {
      gradient.template topLeftCorner<dim, dim>().diagonal().setConstant(s.divergence / dim);
    } else if (correction != RateCorrection::none && det > 0.2 && det < 5.0) {
      gradient.template topLeftCorner<dim, dim>() = velocity_sum * support.inverse();
    } else {
      gradient.template topLeftCorner<dim, dim>() = velocity_sum;
    }
    const double rho = p_.density[a];
    const bool corrected = settings_.momentum_correction && strength;
    if (corrected) correct_momentum(a, s);
    p_.velocity_gradient[a] = gradient;
    if (correction == RateCorrection::divergence || correction == RateCorrection::vacuum) {
      p_.velocity_gradient[a].template topLeftCorner<dim, dim>() =
          surface_strain_rate(a, velocity_sum, correction);
    }
    // Eq. 1, continuity. Fluids (the products) sum over all neighbours, as the study writes it:
    // consistent with the energy equation's work on the other material (with same-material
    // neighbours only, products next to the receding steel lost energy without expanding).
    // Strength materials use their own (corrected) velocity gradient: with the products'
    // motion in it, the steel at the bore dilated, went into tension and failed in the first
    // microseconds (18 % of the 1:1 ring failed by 10 us, against 4 % this way).
    p_.density_rate[a] = -rho * gradient.trace() + density_diffusion(a, s.density_laplacian);
    if (energy) {  // (the trapezoidal energy equation's rate, and its power for the correction)
      stress_power_[a].setZero();
      stress_power_[a].template topLeftCorner<dim, dim>() = weighted / (rho * rho);
      if (corrected) stress_power_[a] += momentum_correction_power(a, s);
      p_.energy_rate[a] = contract(p_.stress[a], stress_power_[a]) + heating +
                          interface_power(a, s.other_work / (rho * rho));
    }
    max_mu_[a] = s.max_mu;
  }
}

template <int dim>
Eigen::Matrix<double, dim, dim, Eigen::RowMajor> Simulation<dim>::surface_strain_rate(
    std::size_t a, const Eigen::Matrix<double, dim, dim, Eigen::RowMajor>& uncorrected,
    RateCorrection correction) const {
  // Where the products fill the support (the interface's divergence) M_all ~ I: Eq. 1's rate.
  if (correction != RateCorrection::vacuum ||
      settings_.surface_strain_rate == SurfaceStrainRate::uncorrected) {
    return uncorrected;
  }
  return uncorrected * p_.kernel_correction[a].template topLeftCorner<dim, dim>();
}

template <int dim>
void Simulation<dim>::correct_momentum(std::size_t a, const RateSums<dim>& s) {
  using Block = Eigen::Matrix<double, dim, dim, Eigen::RowMajor>;
  const Tensor3 correction = momentum_correction<dim>(
      Block(Eigen::Map<const Block>(&s.filled_moment[0][0])), settings_.momentum_correction_floor);
  p_.kernel_correction[a] = correction;
}

template <int dim>
Tensor3 Simulation<dim>::momentum_correction_power(std::size_t a, const RateSums<dim>& s) const {
  // The energy equation of the corrected momentum equation (total energy conserved): the own
  // material's share of the stress power read with L, sum m_b (v_b - v_a) (x) L^T grad W.
  using Block = Eigen::Matrix<double, dim, dim, Eigen::RowMajor>;
  const Block own = Eigen::Map<const Block>(&s.own_weighted[0][0]);
  const double rho = p_.density[a];
  Tensor3 power = Tensor3::Zero();
  power.template topLeftCorner<dim, dim>() =
      (own * p_.kernel_correction[a].template topLeftCorner<dim, dim>() - own) / (rho * rho);
  return power;
}

template <int dim>
double Simulation<dim>::pair_energy_rate(std::size_t a, const Tensor3& sigma, const Tensor3& power,
                                         double heating, double other_work) const {
  const double interface =
      settings_.interface_pressure_contact ? -contact_pressure(p_.stress[a]) * other_work : 0.0;
  return contract(sigma, power) + heating + interface;
}

template <int dim>
void Simulation<dim>::add_pair_work(double dt) {
  // The forces of the last evaluation (x^n, sigma^n, rho^n, c^n, Pi from v^{n-1/2}) act over the
  // previous step's second half kick and this step's first. Over those the particles move, on
  // average, at work_velocity_ (v^{n-1/2} + v^n over the first, v^n + v^{n+1/2} over the
  // second, halved and weighted with the half steps): each pair's force times the difference
  // of its ends' work velocities, summed as Eq. 1's energy equation shares it, is the kinetic
  // energy those forces gave, which the internal energy loses (docs/sph.md, "The compatible
  // energy equation").
  const double mean_dt = 0.5 * (previous_dt_ + dt);
  for (std::size_t g = p_.n_real; g < p_.size(); ++g) {  // ghosts: v^{n-1/2} of the last refresh
    viscosity_velocity_[g] = p_.velocity[g];
  }
  std::swap(p_.velocity, work_velocity_);
  refresh_ghosts(GhostUpdate::kinematics);  // the ghosts' work velocities
  PairInputs<dim> in = pair_inputs();
  in.viscosity_velocity = viscosity_velocity_.data()->data();
  const PairInputs<dim> others = bonds_.others(in);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    if (!p_.active[a]) continue;
    p_.energy_rate[a] = pair_work_rate(in, others, a);  // also the next EOS update's predictor
    p_.specific_energy[a] += mean_dt * p_.energy_rate[a];
  }
  std::swap(p_.velocity, work_velocity_);  // (the ghosts' are refreshed after the drift)
}

template <int dim>
double Simulation<dim>::pair_work_rate(const PairInputs<dim>& in, const PairInputs<dim>& others,
                                       std::size_t a) const {
  // The terms of compute_forces: the bonds' and the other pairs' for a bonded particle (with
  // its contact stress), Eq. 1's pairs (momentum correction, artificial stress) for the others.
  const bool bonded = p_.bonded[a] != 0;
  const PairInputs<dim>& pairs = bonded ? others : in;
  const std::size_t begin = bonded ? bonds_.others_begin(a) : search_.begin(a);
  const std::size_t end = bonded ? bonds_.others_end(a) : search_.end(a);
  const bool strength = materials_[p_.material[a]]->hardening() != nullptr;
  const bool corrected = in.corrected_stress_over_rho2 != nullptr && !uniform_fluid_[a] && strength;
  const RateSums<dim> s = uniform_fluid_[a] ? uniform_fluid_work_sums<dim>(pairs, a, begin, end)
                          : strength        ? work_sums<dim, true>(pairs, a, begin, end)
                                            : work_sums<dim, false>(pairs, a, begin, end);
  using Block = Eigen::Matrix<double, dim, dim, Eigen::RowMajor>;
  const double rho = p_.density[a];
  Tensor3 power = Tensor3::Zero();
  power.template topLeftCorner<dim, dim>() =
      Eigen::Map<const Block>(&s.weighted[0][0]) / (rho * rho);
  if (corrected) power += momentum_correction_power(a, s);
  double heating = s.viscous_heating;
  if (has_artificial_stress_[a] != 0 || s.artificial_stress_neighbours > 0) {
    heating += artificial_stress_heating<dim>(pairs, a, begin, end);
  }
  const Tensor3 sigma = bonded ? contact_stress(a) : p_.stress[a];
  const double rate = pair_energy_rate(a, sigma, power, heating, s.other_work / (rho * rho));
  return bonded ? rate + bond_work(in, p_, bonds_, a) : rate;
}

template <int dim>
typename Simulation<dim>::RateCorrection Simulation<dim>::rate_correction(
    bool strength, int other_material_neighbours) const {
  if (!strength) return RateCorrection::none;
  if (settings_.gradient_correction) return RateCorrection::full;
  if (other_material_neighbours > 0 &&
      settings_.interface_gradient_correction != InterfaceCorrection::off) {
    return settings_.interface_gradient_correction == InterfaceCorrection::full
               ? RateCorrection::full
               : RateCorrection::divergence;
  }
  return settings_.divergence_correction ? RateCorrection::vacuum : RateCorrection::none;
}

template <int dim>
double Simulation<dim>::density_diffusion(std::size_t a, double density_laplacian) const {
  // Molteni & Colagrossi 2009: delta h c lap(rho), a diffusion of coefficient delta h c that
  // damps the layer-to-layer density mode the symmetric momentum equation cannot see (an
  // alternating pressure exerts no force on an interior particle; docs/sph.md "The dust").
  const double delta = numerics_[p_.material[a]].density_diffusion;
  return delta * p_.smoothing_length[a] * p_.sound_speed[a] * density_laplacian;
}

template <int dim>
double Simulation<dim>::interface_power(std::size_t a, double other_power) {
  if (!settings_.interface_pressure_contact) return 0.0;
  other_power_[a] = other_power;
  return -contact_pressure(p_.stress[a]) * other_power;  // -max(p, 0) I : ...
}

template <int dim>
Tensor3 Simulation<dim>::contact_stress(std::size_t b) const {
  if (!p_.bonded[b]) return p_.stress[b];
  return -contact_pressure(p_.stress[b]) * Tensor3::Identity();
}

template <int dim>
void Simulation<dim>::bonded_rates(const PairInputs<dim>& in, const PairInputs<dim>& others,
                                   std::size_t a) {
  const RateSums<dim> s = rates_of(others, a, bonds_.others_begin(a), bonds_.others_end(a), true);
  const BondRates r = bond_rates(in, p_, bonds_, a);
  const double rho = p_.density[a];
  p_.velocity_gradient[a] = r.velocity_gradient;
  p_.deformation_gradient[a] = r.deformation_gradient;
  p_.bond_reach[a] = bond_search_radius(r.longest_bond);
  torn_[a] = r.torn || bonds_.detached(a);
  // Continuity with the bonds' L, not rho0 / det F: when a neighbour fails, the bonds' stencil
  // changes and F jumps (the motion around a crack is not affine); rho, and with it the EOS
  // pressure, must not (a 1 % jump of det F is 1.6 GPa in the steel).
  p_.density_rate[a] = torn_[a] ? 0.0 : -rho * r.velocity_gradient.trace();
  max_mu_[a] = s.max_mu;
  if (settings_.compatible_energy) return;  // its energy comes from add_pair_work
  // de/dt = P : dF / rho0 = sigma : L / rho over the bonds (to which the trapezoidal rule
  // applies), and Eq. 1's sum over the other pairs with the contact stress
  const Tensor3 power = r.velocity_gradient / rho;
  using Block = Eigen::Matrix<double, dim, dim, Eigen::RowMajor>;
  Tensor3 pair_power = Tensor3::Zero();
  pair_power.template topLeftCorner<dim, dim>() =
      Eigen::Map<const Block>(&s.weighted[0][0]) / (rho * rho);
  stress_power_[a] = power;
  p_.energy_rate[a] = contract(p_.stress[a], power) + s.viscous_heating +
                      contract(contact_stress(a), pair_power) +
                      interface_power(a, s.other_work / (rho * rho));
}

template <int dim>
RateSums<dim> Simulation<dim>::rates_of(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                        std::size_t end, bool strength) const {
  if (settings_.compatible_energy) {  // the kinematic sums: the energy comes from add_pair_work
    return uniform_fluid_[a] ? uniform_fluid_kinematic_rate_sums<dim>(in, a, begin, end)
           : strength        ? kinematic_rate_sums<dim, true>(in, a, begin, end)
                             : kinematic_rate_sums<dim, false>(in, a, begin, end);
  }
  return uniform_fluid_[a] ? uniform_fluid_rate_sums<dim>(in, a, begin, end)
         : strength        ? rate_sums<dim, true>(in, a, begin, end)
                           : rate_sums<dim, false>(in, a, begin, end);
}

template <int dim>
void Simulation<dim>::update_materials(double dt) {
  const std::size_t n = p_.n_real;
  std::size_t failed_particle = n;
  std::string failure;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) {
    if (!p_.active[a]) continue;
    try {
      const double old_density = p_.density[a];
      if (!summation_density_.empty() && summation_density_[a] > 0) {
        p_.density[a] = summation_density_[a];
      } else {  // rho' / rho constant over the step, integrated exactly: rho stays positive.
        p_.density[a] *= std::exp(dt * p_.density_rate[a] / p_.density[a]);
      }
      // The compatible energy equation has added the work up to this step's first half kick;
      // the EOS reads it with the second half's predicted from that work's rate.
      const double committed_energy = p_.specific_energy[a];
      if (!settings_.compatible_energy) p_.specific_energy[a] += dt * p_.energy_rate[a];
      if (settings_.variable_smoothing) {
        // clamped about the h of the particle's own spacing at rest, (m / rho0)^(1/dim): a
        // charge laid out coarser than the steel keeps its own range
        const int m = p_.material[a];
        const double factor = smoothing_factor_of(numerics_[m], settings_);
        const double h0 = factor * spacing_of<dim>(p_.mass[a] / materials_[m]->reference_density());
        const double h = factor * spacing_of<dim>(p_.mass[a] / p_.density[a]);
        p_.smoothing_length[a] = std::clamp(h, 0.5 * h0, settings_.max_smoothing_growth * h0);
      }
      DeformationStep step;
      const Tensor3& L = p_.velocity_gradient[a];
      step.rate_of_deformation = 0.5 * (L + L.transpose());
      step.spin = 0.5 * (L - L.transpose());
      step.dt = dt;
      step.density = p_.density[a];
      step.specific_internal_energy = settings_.compatible_energy
                                          ? committed_energy + 0.5 * dt * p_.energy_rate[a]
                                          : p_.specific_energy[a];
      step.time = time_;
      const Material& material = *materials_[p_.material[a]];
      const bool was_failed = p_.history[a].failed;
      if (p_.bonded[a] && torn_[a]) p_.history[a].failed = true;  // cut out of its body
      const StressUpdate u = material.update(step, p_.history[a]);
      if (p_.history[a].failed && !was_failed) record_failure(a, u);
      // Trapezoidal correction of the stress power: the rates used sigma^n.
      const Tensor3 old_stress = p_.stress[a];
      p_.stress[a] = u.cauchy_stress;
      if (p_.bonded[a] && !p_.history[a].failed) {  // the bulk viscosity is in the stress
        const MaterialNumerics& n = numerics_[p_.material[a]];
        const double q = bulk_viscosity(p_.density[a], spacing_of<dim>(p_.mass[a] / p_.density[a]),
                                        u.sound_speed, L.trace(), n.bulk_viscosity_linear,
                                        n.bulk_viscosity_quadratic);
        p_.stress[a] -= q * Tensor3::Identity();
      }
      // The forces of the second half kick use sigma^{n+1} / rho^{n+1}^2 (Eq. 1), the rates
      // sigma^n / rho^n^2; the bonds' forces do not divide by rho.
      const double ratio = p_.bonded[a] ? 1.0 : old_density / p_.density[a];
      if (!settings_.compatible_energy) {
        p_.specific_energy[a] +=
            0.5 * dt * contract(ratio * ratio * p_.stress[a] - old_stress, stress_power_[a]);
      }
      if (!settings_.compatible_energy &&
          settings_.interface_pressure_contact) {  // the same for the interface's pressure
        const double change =
            ratio * ratio * contact_pressure(p_.stress[a]) - contact_pressure(old_stress);
        p_.specific_energy[a] -= 0.5 * dt * change * other_power_[a];
      }
      if (p_.bonded[a]) {
        p_.bonded[a] = !p_.history[a].failed;  // a failed particle loses its bonds
        set_bond_stress(a);
      }
      p_.pressure[a] = u.pressure;
      p_.sound_speed[a] = u.sound_speed;
      const double epsilon = numerics_[p_.material[a]].artificial_stress;
      p_.artificial_stress[a] = (epsilon > 0 && !p_.history[a].failed)
                                    ? artificial_stress_of(u.cauchy_stress, p_.density[a], epsilon)
                                    : Tensor3::Zero();
    } catch (const std::exception& e) {
#pragma omp critical
      if (a < failed_particle) {
        failed_particle = a;
        failure = e.what();
      }
    }
  }
  if (failed_particle < n) {
    std::ostringstream m;
    m << "step " << steps_ << ", t = " << time_ << " s, particle id " << p_.id[failed_particle]
      << ": " << failure;
    throw NumericalBlowUp(m.str());
  }
}

template <int dim>
void Simulation<dim>::record_failure(std::size_t a, const StressUpdate& u) {
  FailureRecord r;
  r.id = p_.id[a];
  r.material = p_.material[a];
  r.role = p_.role[a];
  r.time = time_;  // update_materials runs after the drift: time_ is already t^{n+1}
  for (int d = 0; d < dim; ++d) {
    r.position[d] = p_.position[a][d];
    r.initial_position[d] = p_.initial_position[a][d];
  }
  const MaterialState& state = p_.history[a];
  r.torn = p_.bonded[a] && torn_[a];
  r.triaxiality = u.triaxiality;
  r.equivalent_stress = u.equivalent_stress;
  r.pressure = -u.triaxiality * u.equivalent_stress;  // eta = -p / sigma_eq (Eq. 17)
  r.plastic_strain = state.plastic_strain;
  r.plastic_strain_rate = state.plastic_strain_rate;
  r.temperature = state.temperature;
  r.density = p_.density[a];
  r.specific_energy = p_.specific_energy[a];  // before the trapezoidal correction, as the seam saw
  const Tensor3& s = p_.stress[a];            // sigma^n, not yet replaced by the failed stress
  r.last_stress = {s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(0, 2), s(1, 2)};
  const std::uint32_t* neighbour = search_.neighbour_data();
  for (std::size_t k = search_.begin(a); k < search_.end(a); ++k) {
    ++r.neighbours;
    if (p_.role[neighbour[k]] == Role::explosive) ++r.product_neighbours;
  }
#pragma omp critical(ringfrag_failure_record)
  failures_.push_back(r);
}

template <int dim>
void Simulation<dim>::compute_forces() {
  const std::size_t n = p_.n_real;
  prepare_force_inputs();
  const PairInputs<dim> in = pair_inputs();
  const PairInputs<dim> others = bonds_.others(in);
  if (has_bonds_) hourglass_acceleration_.assign(n, Vec<dim>::Zero());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) {
    if (!p_.active[a]) continue;
    if (p_.bonded[a]) {  // Eq. 1 over the other pairs, the bonds' terms
      const BondAccelerations<dim> bonds =
          bond_accelerations(in, p_, bonds_, a, numerics_[p_.material[a]].hourglass_control);
      hourglass_acceleration_[a] = bonds.hourglass;
      p_.acceleration[a] =
          pair_acceleration(others, a, bonds_.others_begin(a), bonds_.others_end(a), false) +
          bonds.stress + bonds.hourglass;
      continue;
    }
    p_.acceleration[a] =
        pair_acceleration(in, a, search_.begin(a), search_.end(a), uniform_fluid_[a] != 0);
  }
}

template <int dim>
void Simulation<dim>::prepare_force_inputs() {
  // sigma_b / rho_b^2 once per particle (ghosts included) instead of once per pair.
  resize_discarding(stress_over_rho2_, p_.size());
  resize_discarding(pressure_over_rho2_, p_.size());
  const bool pressure_contact = settings_.interface_pressure_contact;
  if (pressure_contact) resize_discarding(contact_pressure_over_rho2_, p_.size());
#pragma omp parallel for
  for (std::size_t b = 0; b < p_.size(); ++b) {
    const double inverse_rho2 = 1.0 / (p_.density[b] * p_.density[b]);
    stress_over_rho2_[b] = contact_stress(b) * inverse_rho2;
    // -sigma_xx is p for a fluid (sigma = -p I), the only use; the ghosts of other ranks carry
    // the stress, not the pressure.
    pressure_over_rho2_[b] = -p_.stress[b](0, 0) * inverse_rho2;
    if (pressure_contact) {
      contact_pressure_over_rho2_[b] = contact_pressure(p_.stress[b]) * inverse_rho2;
    }
  }
  if (settings_.momentum_correction) {
    resize_discarding(corrected_stress_over_rho2_, p_.size());
#pragma omp parallel for
    for (std::size_t b = 0; b < p_.size(); ++b) {
      corrected_stress_over_rho2_[b] = stress_over_rho2_[b] * p_.kernel_correction[b].transpose();
    }
  }
  flag_artificial_stress();
  refresh_viscosity_coefficients();
}

template <int dim>
Vec<dim> Simulation<dim>::pair_acceleration(const PairInputs<dim>& in, std::size_t a,
                                            std::size_t begin, std::size_t end,
                                            bool uniform_fluid) const {
  // sum_b m_b (S_a + S_b) grad = S_a sum_b m_b grad + sum_b m_b S_b grad
  const bool corrected = in.corrected_stress_over_rho2 != nullptr && !uniform_fluid &&
                         materials_[p_.material[a]]->hardening() != nullptr;
  const ForceSums<dim> s = uniform_fluid ? uniform_fluid_force_sums<dim>(in, a, begin, end)
                           : corrected   ? corrected_force_sums<dim>(in, a, begin, end)
                                         : force_sums<dim>(in, a, begin, end);
  const Vec<dim> mass_gradient = Eigen::Map<const Vec<dim>>(s.mass_gradient);
  const Vec<dim> other_mass_gradient = Eigen::Map<const Vec<dim>>(s.other_mass_gradient);
  Vec<dim> acc = Eigen::Map<const Vec<dim>>(s.acceleration);
  if (has_artificial_stress_[a] != 0 || s.artificial_stress_neighbours > 0) {
    acc += Eigen::Map<const Vec<dim>>(
        artificial_stress_acceleration<dim>(in, a, begin, end).acceleration);
  }
  if (corrected) {  // S_a L_a^T over the own material, S_a over the others
    acc += apply<dim>(corrected_stress_over_rho2_[a], mass_gradient);
    if (!settings_.interface_pressure_contact) {
      acc += apply<dim>(stress_over_rho2_[a], other_mass_gradient);
    }
  } else {
    acc += apply<dim>(stress_over_rho2_[a], mass_gradient);
  }
  if (settings_.interface_pressure_contact) {  // -max(p_a, 0) I / rho_a^2 across an interface
    acc -= contact_pressure_over_rho2_[a] * other_mass_gradient;
  }
  return acc;
}

template <int dim>
std::vector<Vec<dim>> Simulation<dim>::pair_forces(Role from, Role on) const {
  std::vector<Vec<dim>> force(p_.n_real, Vec<dim>::Zero());
  const PairInputs<dim> all = pair_inputs();
#pragma omp parallel
  {
    // The neighbour list of a restricted to role `from` (one buffer per thread), summed by the
    // forces loop's own code.
    std::vector<std::uint32_t> neighbour;
    std::vector<float> gradient_factor;
#pragma omp for schedule(dynamic, 256)
    for (std::size_t a = 0; a < p_.n_real; ++a) {
      if (!p_.active[a] || p_.role[a] != on) continue;
      neighbour.clear();
      gradient_factor.clear();
      for (std::size_t k = search_.begin(a); k < search_.end(a); ++k) {
        if (p_.role[all.neighbour[k]] != from) continue;
        neighbour.push_back(all.neighbour[k]);
        gradient_factor.push_back(all.gradient_factor[k]);
      }
      if (neighbour.empty()) continue;
      PairInputs<dim> in = all;
      in.neighbour = neighbour.data();
      in.gradient_factor = gradient_factor.data();
      force[a] = p_.mass[a] * pair_acceleration(in, a, 0, neighbour.size(), false);
    }
  }
  return force;
}

template <int dim>
Vec<dim> Simulation<dim>::load_acceleration(std::size_t a) const {
  Vec<dim> g = Vec<dim>::Zero();
  if (boundaries_.surface_pressure && p_.surface_area[a] > 0) {
    const double force = boundaries_.surface_pressure(time_, p_.position[a]) * p_.surface_area[a];
    g -= (force / p_.mass[a]) * p_.surface_normal[a];  // pushes against n
  }
  if (boundaries_.body_acceleration)
    g += boundaries_.body_acceleration(time_, p_.initial_position[a], p_.position[a]);
  return g;
}

template <int dim>
bool Simulation<dim>::has_loads() const {
  return boundaries_.surface_pressure || boundaries_.body_acceleration;
}

template <int dim>
void Simulation<dim>::apply_loads() {
  if (!has_loads()) return;
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    if (p_.active[a]) p_.acceleration[a] += load_acceleration(a);
  }
}

template <int dim>
double Simulation<dim>::load_work(double half_dt) const {
  // The work of the loads over one half kick v -> v + half_dt a, with the velocity's mean over
  // it: exactly the kinetic energy the loads alone would give (velocity Verlet).
  if (!has_loads()) return 0.0;
  return half_kick_work(half_dt, [this](std::size_t a) { return load_acceleration(a); });
}

template <int dim>
double Simulation<dim>::hourglass_work(double half_dt) const {
  if (hourglass_acceleration_.size() != p_.n_real) return 0.0;  // none yet
  return half_kick_work(half_dt, [this](std::size_t a) { return hourglass_acceleration_[a]; });
}

template <int dim>
template <class Acceleration>
double Simulation<dim>::half_kick_work(double half_dt, Acceleration&& part) const {
  double work = 0;
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    if (!p_.active[a] || p_.fixed[a]) continue;
    const Vec<dim> force = p_.mass[a] * part(a);
    work += half_dt * force.dot(p_.velocity[a] + 0.5 * half_dt * p_.acceleration[a]);
  }
  return work;
}

template <int dim>
void Simulation<dim>::check_state() const {
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    if (!p_.active[a]) continue;
    const bool finite = p_.position[a].allFinite() && p_.velocity[a].allFinite() &&
                        std::isfinite(p_.specific_energy[a]);
    if (!finite || !(p_.density[a] > 0)) {
      std::ostringstream m;
      m << "step " << steps_ << ", t = " << time_ << " s, particle id " << p_.id[a] << " at "
        << p_.position[a].transpose() << ": " << (finite ? "non-positive density " : "NaN state ")
        << p_.density[a] << " kg/m^3";
      throw NumericalBlowUp(m.str());
    }
  }
}

template <int dim>
EnergyBalance Simulation<dim>::energy() const {
  EnergyBalance e;
  for (std::size_t a = 0; a < p_.n_real; ++a) {
    if (!p_.active[a]) continue;
    e.kinetic += 0.5 * p_.mass[a] * p_.velocity[a].squaredNorm();
    e.internal += p_.mass[a] * p_.specific_energy[a];
  }
  if (settings_.compatible_energy && viscosity_velocity_.size() >= p_.n_real) {
    // The last half kick's pair work, which add_pair_work adds to e at the next step: the
    // forces' share of the acceleration times the mean velocity over that kick.
    const double half_dt = 0.5 * previous_dt_;
    for (std::size_t a = 0; a < p_.n_real; ++a) {
      if (!p_.active[a] || p_.fixed[a]) continue;
      Vec<dim> pair = p_.acceleration[a] - load_acceleration(a);
      if (hourglass_acceleration_.size() == p_.n_real) pair -= hourglass_acceleration_[a];
      const Vec<dim> mean_velocity = 0.5 * (viscosity_velocity_[a] + p_.velocity[a]);
      e.internal -= half_dt * p_.mass[a] * pair.dot(mean_velocity);
    }
  }
  e.removed = removed_energy_;
  e.external_work = external_work_;
  e.hourglass_work = hourglass_work_;
  return e;
}

template <int dim>
void Simulation<dim>::sort_by_cell() {
  sort_pending_ = true;
}

template <int dim>
void Simulation<dim>::permute_by_cell() {
  p_.remove_ghosts();
  const std::vector<std::size_t> order = search_.cell_order(p_.n_real);
  if (order.size() == p_.n_real) {
    for (std::vector<double>* values : {&max_mu_, &cost_}) {
      if (values->size() != order.size()) continue;  // cost_: distributed runs only
      std::vector<double> moved(order.size());
      for (std::size_t k = 0; k < order.size(); ++k) moved[k] = (*values)[order[k]];
      *values = std::move(moved);
    }
    p_.permute(order);
  }
  sort_pending_ = false;
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace ringfrag::sph
