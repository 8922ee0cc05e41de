#include "fem/model.hpp"

#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/data_out.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fem/erosion.hpp"

namespace ringfrag::fem {

using namespace dealii;

namespace {

/// Adds the lifetime of the object to a seconds counter (the profile in summary.json).
class ScopedTimer {
 public:
  explicit ScopedTimer(double& seconds) : seconds_(seconds), start_(Clock::now()) {}
  ~ScopedTimer() { seconds_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  double& seconds_;
  Clock::time_point start_;
};

/// Smallest time step before a run is declared unstable [s].
constexpr double kTimeStepFloor = 1e-14;

double radius_of(const Vector3& x) { return std::hypot(x[0], x[1]); }

Vector3 radial_unit(const Vector3& x) {
  const double r = radius_of(x);
  return r > 0 ? Vector3(x[0] / r, x[1] / r, 0.0) : Vector3::Zero();
}

/// sigma_theta_theta, sigma_rr at the point x.
double hoop_component(const Tensor3& stress, const Vector3& x) {
  const Vector3 e = radial_unit(x), t(-e[1], e[0], 0.0);
  return t.dot(stress * t);
}
double radial_component(const Tensor3& stress, const Vector3& x) {
  const Vector3 e = radial_unit(x);
  return e.dot(stress * e);
}

Vector3 centroid(const NodeVectors& x) {
  Vector3 c = Vector3::Zero();
  for (const Vector3& p : x) c += p / kNodes;
  return c;
}

Vector3 point_position(const NodeVectors& x, int q) {
  Vector3 p = Vector3::Zero();
  for (int v = 0; v < kNodes; ++v) p += shape_value(q, v) * x[v];
  return p;
}

}  // namespace

ExplicitModel::ExplicitModel(MPI_Comm comm, const MeshData& mesh, const Material& material,
                             ModelSettings settings, SurfacePressure bore_pressure,
                             Vector3 initial_velocity)
    : comm_(comm),
      material_(material),
      settings_(settings),
      bore_pressure_(std::move(bore_pressure)),
      triangulation_(comm),
      fe_(FE_Q<3>(1), 3),
      dof_handler_(triangulation_) {
  setup(mesh, initial_velocity);
}

void ExplicitModel::setup(const MeshData& mesh, Vector3 initial_velocity) {
  points_ = settings_.one_point ? 1 : kPoints;
  create_mesh(mesh);
  create_vectors();
  std::vector<types::global_dof_index> dofs(fe_.n_dofs_per_cell());
  elements_.reserve(triangulation_.n_locally_owned_active_cells());
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    cell->get_dof_indices(dofs);
    elements_.push_back(create_element(cell, dofs, initial_velocity));
    total_mass_ += elements_.back().mass;
  }
  mass_.compress(VectorOperation::add);  // lumped (row-sum) masses, summed over ranks
  total_mass_ = Utilities::MPI::sum(total_mass_, comm_);
  for (const Element& e : elements_) {
    for (int f : e.bore_faces) {
      for (int a : face_nodes(f)) exposed_.local_element(e.dofs[3 * a]) = 1;
    }
  }
  share_exposure();
  if (settings_.bore_speed > 0) find_driven_nodes();
  velocity_.update_ghost_values();
  displacement_.update_ghost_values();
  compute_forces(false, 0.0);
}

void ExplicitModel::set_initial_velocity(const std::function<Vector3(const Vector3& x)>& v) {
  if (steps_ > 0) throw std::logic_error("fem: set_initial_velocity after the first step");
  for (const Element& e : elements_) {
    const NodeVectors x = gather(reference_, e);
    for (int a = 0; a < kNodes; ++a) {
      const Vector3 velocity = v(x[a]);
      for (int d = 0; d < 3; ++d) velocity_.local_element(e.dofs[3 * a + d]) = velocity[d];
    }
  }
  velocity_.update_ghost_values();
}

void ExplicitModel::create_mesh(const MeshData& mesh) {
  std::vector<Point<3>> vertices;
  for (const Vector3& x : mesh.vertices) vertices.emplace_back(x[0], x[1], x[2]);
  std::vector<CellData<3>> cells(mesh.cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (int v = 0; v < 8; ++v) cells[c].vertices[v] = mesh.cells[c][v];
  }
  triangulation_.create_triangulation(vertices, cells, SubCellData());
  for (const auto& cell : triangulation_.active_cell_iterators()) {
    for (const unsigned f : cell->face_indices()) {
      if (!cell->face(f)->at_boundary()) continue;
      const Point<3> c = cell->face(f)->center();
      cell->face(f)->set_boundary_id(mesh.boundary_of(Vector3(c[0], c[1], c[2])));
    }
  }
  n_elements_global_ = triangulation_.n_global_active_cells();
  dof_handler_.distribute_dofs(fe_);
}

void ExplicitModel::create_vectors() {
  IndexSet relevant;
  DoFTools::extract_locally_relevant_dofs(dof_handler_, relevant);
  for (Vector* v : {&reference_, &displacement_, &velocity_, &internal_force_, &external_force_,
                    &mass_, &exposed_})
    v->reinit(dof_handler_.locally_owned_dofs(), relevant, comm_);
  const auto& partitioner = *reference_.get_partitioner();
  dof_component_.assign(partitioner.locally_owned_size() + partitioner.n_ghost_indices(), 0);
}

ExplicitModel::Element ExplicitModel::create_element(
    const DoFHandler<3>::active_cell_iterator& cell,
    const std::vector<types::global_dof_index>& dofs, const Vector3& initial_velocity) {
  const auto& partitioner = *reference_.get_partitioner();
  Element e;
  e.active_cell_index = cell->active_cell_index();
  e.cell_index = cell->index();
  for (unsigned i = 0; i < dofs.size(); ++i) {
    const auto [component, vertex] = fe_.system_to_component_index(i);
    const unsigned local = partitioner.global_to_local(dofs[i]);
    e.dofs[3 * vertex + component] = local;
    dof_component_[local] = static_cast<unsigned char>(component);
    reference_.local_element(local) = cell->vertex(vertex)[component];
    velocity_.local_element(local) = initial_velocity[component];
  }
  NodeVectors x;
  for (int v = 0; v < kNodes; ++v) {
    const Point<3> p = cell->vertex(v);
    x[v] = Vector3(p[0], p[1], p[2]);
  }
  const HexGeometry g = hex_geometry(x);
  if (g.inverted) throw std::runtime_error("fem: an element of the initial mesh is inverted");
  const double rho0 = material_.reference_density();
  e.mass = rho0 * g.volume;
  e.node_mass.fill(0.0);
  e.initial_extent = {INFINITY, 0.0, INFINITY, -INFINITY};
  for (const Vector3& p : x) {
    e.initial_extent[0] = std::min(e.initial_extent[0], radius_of(p));
    e.initial_extent[1] = std::max(e.initial_extent[1], radius_of(p));
    e.initial_extent[2] = std::min(e.initial_extent[2], p[2]);
    e.initial_extent[3] = std::max(e.initial_extent[3], p[2]);
  }
  for (int q = 0; q < kPoints; ++q) {
    // Lumped masses: the row sums of the consistent mass matrix (8-point rule) either way; a
    // one-point element's single point carries the element's mass.
    for (int v = 0; v < kNodes; ++v)
      e.node_mass[v] += shape_value(q, v) * rho0 * g.volume_weight[q];
    e.point_mass[q] = points_ == 1 ? (q == 0 ? e.mass : 0.0) : rho0 * g.volume_weight[q];
    // The points an element does not use (a one-point element's 1 ... 7) keep the default
    // state: nothing reads them.
    if (q < points_)
      e.state[q] = material_.initial_state(8ull * cell->index() + q, point_location(x, q));
    e.energy[q] = material_.initial_specific_internal_energy();
    e.stress[q].setZero();
  }
  for (int v = 0; v < kNodes; ++v) {
    for (int d = 0; d < 3; ++d) mass_.local_element(e.dofs[3 * v + d]) += e.node_mass[v];
  }
  for (const unsigned f : cell->face_indices()) {
    // Coarse cells (no refinement, fem/mesh.hpp): a neighbour's index is its global number.
    e.neighbours[f] = cell->at_boundary(f) ? -1 : cell->neighbor(f)->index();
    if (!cell->face(f)->at_boundary()) continue;
    if (cell->face(f)->boundary_id() == kBore) e.bore_faces.push_back(f);
    if (cell->face(f)->boundary_id() == kOuter) e.outer_faces.push_back(f);
    if (cell->face(f)->boundary_id() == kBottom) e.end_faces[0].push_back(f);
    if (cell->face(f)->boundary_id() == kTop) e.end_faces[1].push_back(f);
  }
  for (int f = 0; f < 6; ++f) {
    e.initial_face_area[f] = face_area_vector(x, f).norm();
    e.initial_face_centre[f].setZero();
    for (int a : face_nodes(f)) e.initial_face_centre[f] += x[a] / 4.0;
  }
  // The wave speed at rest, for the first time step (a probe on a copy of the state).
  MaterialState probe = e.state[0];
  DeformationStep rest;
  rest.dt = 1e-12;
  rest.density = rho0;
  rest.specific_internal_energy = e.energy[0];
  e.sound_speed = material_.update(rest, probe).sound_speed;
  return e;
}

NodeVectors ExplicitModel::gather(const Vector& field, const Element& e) const {
  NodeVectors out;
  for (int v = 0; v < kNodes; ++v) {
    for (int d = 0; d < 3; ++d) out[v][d] = field.local_element(e.dofs[3 * v + d]);
  }
  return out;
}

NodeVectors ExplicitModel::positions(const Element& e) const {
  NodeVectors x;
  for (int v = 0; v < kNodes; ++v) {
    for (int d = 0; d < 3; ++d) {
      const unsigned i = e.dofs[3 * v + d];
      x[v][d] = reference_.local_element(i) + displacement_.local_element(i);
    }
  }
  return x;
}

void ExplicitModel::step() {
  const double dt = stable_time_step_;  // dt^{n+1/2}
  const double dt_mean = steps_ == 0 ? 0.5 * dt : 0.5 * (previous_time_step_ + dt);
  const double c = settings_.damping;
  const unsigned n = velocity_.locally_owned_size();
  // v^{n+1/2} = v^{n-1/2} + dt^n a^n, the damping term taken at the mid-point in time.
  for (unsigned i = 0; i < n; ++i) {
    const double a = (external_force_.local_element(i) - internal_force_.local_element(i)) /
                     mass_.local_element(i);
    double& v = velocity_.local_element(i);
    const double before = v;
    v = ((1 - 0.5 * c * dt_mean) * v + dt_mean * a) / (1 + 0.5 * c * dt_mean);
    if (dof_component_[i] == 2) constrain_axial(i, before, v, dt);
  }
  if (!driven_nodes_.empty()) drive_bore(dt_mean, dt);
  if (c > 0) {  // the work of the damping forces c m v, booked as dissipated
    for (unsigned i = 0; i < n; ++i)
      damping_work_ += dt * c * mass_.local_element(i) * std::pow(velocity_.local_element(i), 2);
  }
  double power_before = 0;
  for (unsigned i = 0; i < n; ++i)
    power_before += external_force_.local_element(i) * velocity_.local_element(i);
  for (unsigned i = 0; i < n; ++i)
    displacement_.local_element(i) += dt * velocity_.local_element(i);
  {
    ScopedTimer timer(profile_.communication);
    // Both exchanges in flight at once (their own channels): one wait instead of two.
    displacement_.update_ghost_values_start(0);
    velocity_.update_ghost_values_start(1);
    displacement_.update_ghost_values_finish();
    velocity_.update_ghost_values_finish();
  }
  time_ += dt;
  compute_forces(true, dt);
  double power_after = 0;
  for (unsigned i = 0; i < n; ++i)
    power_after += external_force_.local_element(i) * velocity_.local_element(i);
  external_work_ += 0.5 * dt * (power_before + power_after);
  previous_time_step_ = dt;
  ++steps_;
  if (!std::isfinite(stable_time_step_) || stable_time_step_ < kTimeStepFloor) {
    std::ostringstream m;
    m << "fem: unstable at step " << steps_ << ", t = " << time_ << " s: time step "
      << stable_time_step_ << " s (element " << limiting_element_ << ")";
    throw std::runtime_error(m.str());
  }
}

void ExplicitModel::constrain_axial(unsigned i, double before, double& v, double dt) {
  if (settings_.plane_strain) v = 0;
  if (!settings_.rigid_wall) return;
  // The node may leave the wall z = 0 but not cross it: it lands on it instead.
  const double z = reference_.local_element(i) + displacement_.local_element(i);
  if (z + dt * v >= 0) return;
  const double landing = -z / dt;
  // Energy lost in the node's (perfectly plastic) impact: the work the nodal force would have
  // done over the step, m (v - v_before) (v_before + v_landing) / 2, minus the kinetic energy
  // change, m (v_landing^2 - v_before^2) / 2. Zero for a node resting on the wall.
  damping_work_ += 0.5 * mass_.local_element(i) * (before + landing) * (v - landing);
  v = landing;
}

void ExplicitModel::find_driven_nodes() {
  std::set<std::array<unsigned, 2>> nodes;
  const unsigned owned = velocity_.locally_owned_size();
  for (const Element& e : elements_) {
    for (int f : e.bore_faces) {
      for (int a : face_nodes(f)) {
        if (e.dofs[3 * a] < owned) nodes.insert({e.dofs[3 * a], e.dofs[3 * a + 1]});
      }
    }
  }
  driven_nodes_.assign(nodes.begin(), nodes.end());
  drive_force_.assign(driven_nodes_.size(), 0.0);
}

void ExplicitModel::drive_bore(double dt_mean, double dt) {
  const double t = time_ + 0.5 * dt;  // the half step the velocity belongs to
  const double ramp = settings_.bore_speed_ramp;
  const double speed = settings_.bore_speed * (ramp > 0 ? std::min(t / ramp, 1.0) : 1.0);
  const double c = settings_.damping;
  for (std::size_t k = 0; k < driven_nodes_.size(); ++k) {
    const auto [ix, iy] = driven_nodes_[k];
    const double x = reference_.local_element(ix) + displacement_.local_element(ix);
    const double y = reference_.local_element(iy) + displacement_.local_element(iy);
    const double r = std::hypot(x, y);
    const double ux = x / r, uy = y / r;
    double& vx = velocity_.local_element(ix);
    double& vy = velocity_.local_element(iy);
    // The force that turns the free update into the prescribed velocity, along r.
    const double m = mass_.local_element(ix);
    const double dvr = (speed * ux - vx) * ux + (speed * uy - vy) * uy;
    drive_force_[k] = m * dvr * (1 + 0.5 * c * dt_mean) / dt_mean;
    vx = speed * ux;
    vy = speed * uy;
    external_work_ += dt * drive_force_[k] * speed;
  }
}

void ExplicitModel::compute_forces(bool advance_material, double dt) {
  internal_force_ = 0;
  external_force_ = 0;
  internal_force_.zero_out_ghost_values();
  external_force_.zero_out_ghost_values();
  double min_dt = std::numeric_limits<double>::infinity();
  limiting_element_ = -1;
  {
    ScopedTimer timer(profile_.elements);
    for (Element& e : elements_) {
      if (e.eroded) continue;
      const double element_dt = update_element(e, advance_material ? dt : 0.0);
      if (element_dt < min_dt) {
        min_dt = element_dt;
        limiting_element_ = static_cast<long>(e.cell_index);
      }
    }
  }
  ScopedTimer timer(profile_.communication);
  internal_force_.compress_start(0, VectorOperation::add);
  external_force_.compress_start(1, VectorOperation::add);
  internal_force_.compress_finish(VectorOperation::add);
  external_force_.compress_finish(VectorOperation::add);
  // One reduction for both: any rank's new exposure, and the smallest step (max of -dt).
  double largest[2] = {exposure_changed_ ? 1.0 : 0.0, -min_dt};
  Utilities::MPI::max(largest, comm_, largest);
  if (largest[0] > 0) share_exposure();
  stable_time_step_ = settings_.safety_factor * -largest[1];
}

HexGeometry ExplicitModel::geometry(const NodeVectors& x) const {
  return points_ == 1 ? uniform_strain_geometry(x) : hex_geometry(x);
}

double ExplicitModel::update_element(Element& e, double dt) {
  const NodeVectors x = positions(e);
  const HexGeometry now = geometry(x);
  const double l = characteristic_length(x, now.volume);
  const NodeVectors v = gather(velocity_, e);
  double dilatation = 0;
  if (dt > 0) {
    NodeVectors x_mid;  // x^{n+1/2} = x^{n+1} - dt/2 v^{n+1/2}
    for (int a = 0; a < kNodes; ++a) x_mid[a] = x[a] + (-0.5 * dt) * v[a];
    const HexGeometry mid = geometry(x_mid);
    if (mid.inverted || now.inverted) {
      erode(e, true);
      return std::numeric_limits<double>::infinity();
    }
    PointRates k = rates_and_spins(mid, v);
    dilatation = apply_mean_dilatation(mid, k.rate);
    {
      ScopedTimer timer(profile_.material_update);
      advance_points(e, mid, k.rate, k.spin, dilatation, e.mass / now.volume, l, dt);
    }
    if (e.eroded) return std::numeric_limits<double>::infinity();
  }
  NodeVectors f = internal_forces(now, e.stress);
  if (points_ == 1) {  // the hourglass forces resist, so they enter as internal forces
    const double stiffness = settings_.hourglass_coefficient * (e.mass / now.volume) *
                             e.sound_speed * std::cbrt(now.volume * now.volume) / 4.0;
    const HourglassForces h = hourglass_forces(now, x, v, stiffness);
    for (int a = 0; a < kNodes; ++a) f[a] -= h.force[a];
    hourglass_work_ += dt * h.power;
    damping_work_ += dt * h.power;
  }
  for (int a = 0; a < kNodes; ++a) {
    for (int d = 0; d < 3; ++d) internal_force_.local_element(e.dofs[3 * a + d]) += f[a][d];
  }
  apply_bore_pressure(e, x);
  if (end_pressure_) apply_end_pressure(e, x);
  if (recorded_load_) apply_recorded_load(e, x);
  // Critical step of the element with bulk viscosity (LS-DYNA theory manual, solids):
  // dt = l / (Q + sqrt(Q^2 + c^2)), Q = Q1 c + Q2 l |tr D| in compression.
  const double c = e.sound_speed;
  const double q = dilatation < 0 ? settings_.viscosity_linear * c +
                                        settings_.viscosity_quadratic * l * -dilatation
                                  : 0.0;
  return l / (q + std::sqrt(q * q + c * c));
}

void ExplicitModel::advance_points(Element& e, const HexGeometry& mid,
                                   const std::array<Tensor3, kPoints>& rate,
                                   const std::array<Tensor3, kPoints>& spin, double dilatation,
                                   double density, double length, double dt) {
  std::array<Tensor3, kPoints> stress;
  double sound_speed = 0;
  for (int q = 0; q < points_; ++q) {
    const double work_per_mass = dt * mid.volume_weight[q] / e.point_mass[q];
    DeformationStep step;
    step.rate_of_deformation = rate[q];
    step.spin = spin[q];
    step.dt = dt;
    step.density = density;
    step.specific_internal_energy = e.energy[q] + work_per_mass * contract(e.stress[q], rate[q]);
    step.time = time_;
    const StressUpdate up = material_.update(step, e.state[q]);
    stress[q] = up.cauchy_stress;
    sound_speed = std::max(sound_speed, up.sound_speed);
  }
  // Bulk viscosity (LS-DYNA): q = rho l (Q2 l tr(D)^2 - Q1 c tr(D)) in compression.
  const double viscous_pressure =
      dilatation < 0 ? density * length *
                           (settings_.viscosity_quadratic * length * dilatation * dilatation -
                            settings_.viscosity_linear * sound_speed * dilatation)
                     : 0.0;
  for (int q = 0; q < points_; ++q) {
    const Tensor3 updated = stress[q] - viscous_pressure * Tensor3::Identity();
    const double work_per_mass = dt * mid.volume_weight[q] / e.point_mass[q];
    e.energy[q] += work_per_mass * 0.5 * contract(e.stress[q] + updated, rate[q]);
    e.stress[q] = updated;
  }
  e.sound_speed = sound_speed;
  if (erodes_by_failure(e.state, std::min(settings_.erosion_failed_points, points_), points_))
    erode(e, false);
}

void ExplicitModel::share_exposure() {
  exposed_.compress(VectorOperation::max);
  exposed_.update_ghost_values();
  for (Element& e : elements_) {
    e.loaded_faces.clear();
    for (int f = 0; f < 6; ++f) {
      bool all = true;
      for (int a : face_nodes(f)) all = all && exposed_.local_element(e.dofs[3 * a]) > 0;
      if (all) e.loaded_faces.push_back(f);
    }
  }
  exposure_changed_ = false;
}

void ExplicitModel::erode(Element& e, bool by_distortion) {
  e.eroded = true;
  if (!e.loaded_faces.empty()) {
    // The products reach the faces behind a loaded element that erodes: its nodes are exposed,
    // and every face of a live element whose four nodes are exposed is loaded from the next
    // step on (an exposed face between two live elements is loaded from both sides: no net force).
    for (int v = 0; v < kNodes; ++v) exposed_.local_element(e.dofs[3 * v]) = 1;
    exposure_changed_ = true;
  }
  if (by_distortion) ++n_distorted_;
  if (first_erosion_time_ < 0) first_erosion_time_ = time_;
}

void ExplicitModel::apply_bore_pressure(const Element& e, const NodeVectors& x) {
  for (int f : e.loaded_faces) {
    const BoreLoad load = bore_load(e, x, f);
    for (int a : face_nodes(f)) {
      for (int d = 0; d < 3; ++d)
        external_force_.local_element(e.dofs[3 * a + d]) += 0.25 * load.force[d];
    }
  }
}

void ExplicitModel::apply_end_pressure(const Element& e, const NodeVectors& x) {
  for (int end = 0; end < 2; ++end) {
    for (int f : e.end_faces[end]) {
      Vector3 centre = Vector3::Zero();
      for (int a : face_nodes(f)) centre += x[a] / 4.0;
      const double axial_area = std::fabs(face_area_vector(x, f)[2]);
      const double force = end_pressure_(time_, radius_of(centre), end == 1) * axial_area;
      for (int a : face_nodes(f))
        external_force_.local_element(e.dofs[3 * a + 2]) += 0.25 * (end == 0 ? force : -force);
    }
  }
}

void ExplicitModel::set_recorded_load(std::shared_ptr<const RecordedRingLoad> load) {
  recorded_load_ = std::move(load);
  for (Element& e : elements_) {
    const auto& [r_lo, r_hi, z_lo, z_hi] = e.initial_extent;
    e.load_shares = recorded_load_->overlap(r_lo, r_hi, z_lo, z_hi);
  }
}

void ExplicitModel::apply_recorded_load(const Element& e, const NodeVectors& x) {
  const RingLoadSample g = recorded_load_->acceleration(time_, e.load_shares);
  for (int a = 0; a < kNodes; ++a) {
    const Vector3 force =
        e.node_mass[a] * (g.radial * radial_unit(x[a]) + g.axial * Vector3::UnitZ());
    for (int d = 0; d < 3; ++d) external_force_.local_element(e.dofs[3 * a + d]) += force[d];
  }
}

ExplicitModel::BoreLoad ExplicitModel::bore_load(const Element& e, const NodeVectors& x,
                                                 int face) const {
  // Loading (a) acts on each bore section as a whole (no axial flow of the products): the
  // pressure pushes radially on the face's initial height over its current circumferential
  // width, |A0| r / r0. The SPH ring pressure scene applies the same force (docs/fem.md).
  Vector3 centre = Vector3::Zero();
  for (int a : face_nodes(face)) centre += x[a] / 4.0;
  const Vector3& centre0 = e.initial_face_centre[face];
  BoreLoad load;
  load.pressure = bore_pressure_(time_, centre, centre0);
  if (std::find(e.bore_faces.begin(), e.bore_faces.end(), face) != e.bore_faces.end()) {
    load.area = e.initial_face_area[face] * radius_of(centre) / radius_of(centre0);
    load.force = load.pressure * load.area * radial_unit(centre);
  } else {  // a face exposed by erosion: the pressure acts along its current normal
    const Vector3 area = face_area_vector(x, face);
    load.area = area.norm();
    load.force = -load.pressure * area;
  }
  return load;
}

unsigned long ExplicitModel::n_eroded() const {
  unsigned long n = 0;
  for (const Element& e : elements_) n += e.eroded ? 1 : 0;
  return Utilities::MPI::sum(n, comm_);
}

double ExplicitModel::hourglass_work() const { return Utilities::MPI::sum(hourglass_work_, comm_); }

unsigned long ExplicitModel::n_eroded_by_distortion() const {
  return Utilities::MPI::sum(n_distorted_, comm_);
}

double ExplicitModel::first_erosion_time() const {
  const double t =
      first_erosion_time_ < 0 ? std::numeric_limits<double>::infinity() : first_erosion_time_;
  const double global = Utilities::MPI::min(t, comm_);
  return std::isfinite(global) ? global : -1.0;
}

void ExplicitModel::update_whole_step_velocity() const {
  // The leapfrog velocities live at half steps; energies and histories are taken at the whole
  // step t^{n+1} (where the positions, stresses and work are), v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}
  // with dt = t^{n+1} - t^n, the step just taken (t^{n+1/2} is its middle; at t = 0, v^0).
  // Without this the kinetic energy lags by dt/2 and the energy balance errs by O(dt); with the
  // next step's dt it erred by O(dt) where the step changes (docs/fem.md, "Energy").
  whole_step_velocity_.reinit(velocity_, true);
  for (unsigned i = 0; i < velocity_.locally_owned_size(); ++i) {
    const double a = (external_force_.local_element(i) - internal_force_.local_element(i)) /
                     mass_.local_element(i);
    whole_step_velocity_.local_element(i) =
        velocity_.local_element(i) + 0.5 * previous_time_step_ * a;
  }
  whole_step_velocity_.update_ghost_values();
}

RingMeasures ExplicitModel::measure() const {
  update_whole_step_velocity();
  RingMeasures m;
  m.ring.time = time_;
  // Pass 1: masses, mean radius and radial velocity, extents, energies.
  double mass = 0, eroded_mass = 0, radius_sum = 0, velocity_sum = 0, internal = 0;
  double outer_sum = 0, outer_count = 0, r_min = INFINITY, r_max = 0;
  double z_min = INFINITY, z_max = -INFINITY, node_r_max = 0;
  for (const Element& e : elements_) {
    for (int q = 0; q < kPoints; ++q) internal += e.point_mass[q] * e.energy[q];
    for (int q = 0; q < points_; ++q)
      m.ring.max_damage = std::max(m.ring.max_damage, e.state[q].damage);
    if (e.eroded) {
      eroded_mass += e.mass;
      continue;
    }
    const NodeVectors x = positions(e), v = gather(whole_step_velocity_, e);
    const Vector3 c = centroid(x), vc = centroid(v);
    const double r = radius_of(c);
    mass += e.mass;
    radius_sum += e.mass * r;
    velocity_sum += e.mass * radial_unit(c).dot(vc);
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
    for (const Vector3& p : x) {
      z_min = std::min(z_min, p[2]);
      z_max = std::max(z_max, p[2]);
      node_r_max = std::max(node_r_max, radius_of(p));
    }
    for (int f : e.outer_faces) {
      Vector3 centre = Vector3::Zero();
      for (int a : face_nodes(f)) centre += x[a] / 4.0;
      outer_sum += radius_of(centre);
      outer_count += 1;
    }
  }
  double kinetic = 0;
  for (unsigned i = 0; i < velocity_.locally_owned_size(); ++i)
    kinetic += 0.5 * mass_.local_element(i) * std::pow(whole_step_velocity_.local_element(i), 2);
  double sums[] = {mass,      eroded_mass, radius_sum, velocity_sum,   internal,
                   outer_sum, outer_count, kinetic,    external_work_, damping_work_};
  Utilities::MPI::sum(sums, comm_, sums);
  mass = sums[0];
  m.ring.failed_mass_fraction = sums[1] / (sums[0] + sums[1]);
  m.ring.mean_radius = mass > 0 ? sums[2] / mass : 0.0;
  m.ring.mean_radial_velocity = mass > 0 ? sums[3] / mass : 0.0;
  m.ring.internal_energy = sums[4];
  m.outer_radius = sums[6] > 0 ? sums[5] / sums[6] : 0.0;
  m.ring.kinetic_energy = sums[7];
  m.ring.total_energy = m.ring.kinetic_energy + m.ring.internal_energy;
  m.external_work = sums[8];
  m.damping_work = sums[9];
  // The extremes in one reduction: the minima as maxima of their negatives.
  double largest[] = {m.ring.max_damage, r_max, -r_min, z_max, -z_min, node_r_max};
  Utilities::MPI::max(largest, comm_, largest);
  m.ring.max_damage = largest[0];
  r_max = largest[1];
  r_min = -largest[2];
  m.length = largest[3] + largest[4];
  m.max_radius = largest[5];
  // Pass 2: hoop stress of the mid-wall third (the elements whose centroid lies in it, by the
  // rule both solvers share), and the mean applied bore pressure.
  const MidWallBand band(m.ring.mean_radius, r_min, r_max);
  double hoop[] = {0, 0, 0, 0};  // hoop sum, points, p A sum, A sum
  for (const Element& e : elements_) {
    if (e.eroded) continue;
    const NodeVectors x = positions(e);
    const Vector3 c = centroid(x);
    if (band.contains(radius_of(c))) {
      for (int q = 0; q < points_; ++q) hoop[0] += hoop_component(e.stress[q], c);
      hoop[1] += points_;
    }
    for (int f : e.loaded_faces) {
      const BoreLoad load = bore_load(e, x, f);
      hoop[2] += load.pressure * load.area;
      hoop[3] += load.area;
    }
  }
  Utilities::MPI::sum(hoop, comm_, hoop);
  m.ring.hoop_stress_mid = hoop[1] > 0 ? hoop[0] / hoop[1] : 0.0;
  m.bore_pressure = hoop[3] > 0 ? hoop[2] / hoop[3] : 0.0;
  m.bore_force = hoop[2];
  if (settings_.bore_speed > 0) driven_bore_measures(m);
  return m;
}

void ExplicitModel::driven_bore_measures(RingMeasures& m) const {
  // The reaction pressure: the drive's radial force over the bore's current area 2 pi a L (a:
  // the mean radius of the bore nodes, L: the axial extent of the mesh).
  double sums[3] = {0, 0, 0};  // force, radius sum, nodes
  for (std::size_t k = 0; k < driven_nodes_.size(); ++k) {
    const auto [ix, iy] = driven_nodes_[k];
    sums[0] += drive_force_[k];
    sums[1] += std::hypot(reference_.local_element(ix) + displacement_.local_element(ix),
                          reference_.local_element(iy) + displacement_.local_element(iy));
    sums[2] += 1;
  }
  Utilities::MPI::sum(sums, comm_, sums);
  const double bore_radius = sums[2] > 0 ? sums[1] / sums[2] : 0.0;
  const double area = 2 * 3.14159265358979323846 * bore_radius * m.length;
  m.bore_force = sums[0];
  m.bore_pressure = area > 0 ? sums[0] / area : 0.0;
}

Vector3 ExplicitModel::point_location(const NodeVectors& x, int q) const {
  return points_ == 1 ? centroid(x) : point_position(x, q);
}

PointSample ExplicitModel::sample(const Element& e, const NodeVectors& x, int q) const {
  PointSample s;
  s.position = point_location(x, q);
  s.hoop_stress = hoop_component(e.stress[q], s.position);
  s.radial_stress = radial_component(e.stress[q], s.position);
  s.axial_stress = e.stress[q](2, 2);
  s.plastic_strain = e.state[q].plastic_strain;
  s.temperature = e.state[q].temperature;
  s.damage = e.state[q].damage;
  return s;
}

std::vector<ElementPiece> ExplicitModel::element_pieces() const {
  update_whole_step_velocity();
  std::vector<ElementPiece> out;
  out.reserve(elements_.size());
  for (const Element& e : elements_) {
    ElementPiece p;
    p.cell = e.cell_index;
    p.neighbours = e.neighbours;
    p.mass = e.mass;
    p.eroded = e.eroded;
    p.centre = centroid(positions(e));
    p.velocity = centroid(gather(whole_step_velocity_, e));
    out.push_back(p);
  }
  return out;
}

std::vector<PointSample> ExplicitModel::point_samples() const {
  std::vector<PointSample> out;
  for (const Element& e : elements_) {
    if (e.eroded) continue;
    const NodeVectors x = positions(e);
    for (int q = 0; q < points_; ++q) out.push_back(sample(e, x, q));
  }
  return out;
}

std::vector<ExplicitModel::TracerMember> ExplicitModel::tracer_members(
    const std::array<TracerTarget, kTracers>& targets, double l) const {
  std::vector<TracerMember> members;
  for (const Element& e : elements_) {
    const NodeVectors x0 = gather(reference_, e);
    for (int q = 0; q < points_; ++q) {
      const Vector3 p = point_location(x0, q);
      for (int t = 0; t < kTracers; ++t) {
        const double w = tracer_filter_weight(distance_to(targets[t], p[0], p[1], p[2]), l);
        if (w > 0) members.push_back({e.cell_index, q, t, e.point_mass[q] * w});
      }
    }
  }
  std::sort(members.begin(), members.end(),
            [](const TracerMember& a, const TracerMember& b) { return a.cell < b.cell; });
  return members;
}

std::vector<TracerRecord> ExplicitModel::tracer_records(
    const std::vector<TracerMember>& members) const {
  std::vector<TracerRecord> mine;
  for (const Element& e : elements_) {
    if (e.eroded) continue;
    const auto [first, last] = std::equal_range(
        members.begin(), members.end(), TracerMember{e.cell_index, 0, 0, 0},
        [](const TracerMember& a, const TracerMember& b) { return a.cell < b.cell; });
    if (first == last) continue;
    const NodeVectors x = positions(e);
    for (auto m = first; m != last; ++m) {
      const PointSample p = sample(e, x, m->point);
      const TracerState s{radius_of(p.position), p.position[2],    p.hoop_stress, p.radial_stress,
                          p.axial_stress,        p.plastic_strain, p.temperature, p.damage};
      mine.push_back({m->tracer, 8ull * m->cell + unsigned(m->point), m->weight, s.fields()});
    }
  }
  return mine;
}

std::string ExplicitModel::write_mesh(const std::string& dir, unsigned int index) const {
  const unsigned n_cells = triangulation_.n_active_cells();
  dealii::Vector<float> damage(n_cells), plastic(n_cells), pressure(n_cells), mises(n_cells),
      hoop(n_cells), temperature(n_cells), rank(n_cells);
  std::vector<bool> shown(n_cells, false);
  for (const Element& e : elements_) {
    const unsigned c = e.active_cell_index;
    shown[c] = !e.eroded;
    const NodeVectors x = positions(e);
    for (int q = 0; q < points_; ++q) {
      damage[c] += e.state[q].damage / points_;
      plastic[c] += e.state[q].plastic_strain / points_;
      temperature[c] += e.state[q].temperature / points_;
      pressure[c] += -e.stress[q].trace() / 3.0 / points_;
      mises[c] += von_mises(deviator(e.stress[q])) / points_;
      hoop[c] += hoop_component(e.stress[q], centroid(x)) / points_;
    }
    rank[c] = Utilities::MPI::this_mpi_process(comm_);
  }
  DataOut<3> out;
  // Eroded elements are left out of the picture (issue 4: hidden in the mesh output).
  using Iterator = typename Triangulation<3>::cell_iterator;
  auto next_shown = [shown](const Triangulation<3>& tria, Iterator cell) {
    const auto end = tria.end();
    while (cell != end &&
           !(cell->is_active() && cell->is_locally_owned() && shown[cell->active_cell_index()]))
      ++cell;
    return cell;
  };
  out.set_cell_selection(
      [next_shown](const Triangulation<3>& t) { return next_shown(t, t.begin()); },
      [next_shown](const Triangulation<3>& t, const Iterator& c) {
        Iterator n = c;
        return next_shown(t, ++n);
      });
  out.attach_dof_handler(dof_handler_);
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector_field(
      3, DataComponentInterpretation::component_is_part_of_vector);
  out.add_data_vector(velocity_, std::vector<std::string>(3, "velocity"), DataOut<3>::type_dof_data,
                      vector_field);
  out.add_data_vector(displacement_, std::vector<std::string>(3, "displacement"),
                      DataOut<3>::type_dof_data, vector_field);
  out.add_data_vector(damage, "damage");
  out.add_data_vector(plastic, "plastic_strain");
  out.add_data_vector(pressure, "pressure");
  out.add_data_vector(mises, "von_mises_stress");
  out.add_data_vector(hoop, "hoop_stress");
  out.add_data_vector(temperature, "temperature");
  out.add_data_vector(rank, "rank");
  const MappingQEulerian<3, Vector> mapping(1, dof_handler_, displacement_);
  out.build_patches(mapping);
  // zlib's fastest level: deal.II's default (best) took a tenth of a 2-rank 0.75 mm ring run
  // to 8 us (3 snapshots); the files are 1.1-1.3x larger, their data the same.
  DataOutBase::VtkFlags flags;
  flags.compression_level = DataOutBase::VtkFlags::best_speed;
  out.set_flags(flags);
  return out.write_vtu_with_pvtu_record(dir + "/", "mesh", index, comm_, 4);
}

}  // namespace ringfrag::fem
