// The explicit Lagrangian FE model of the ring (issue 4): Q1 hexahedra with mean dilatation
// (fem/hexahedron.hpp), lumped mass, central differences, bulk viscosity, element erosion,
// on a parallel::distributed::Triangulation; every quadrature point's stress comes from the
// shared library's Material::update (the same seam the SPH particles use).
//
// Formulation: updated Lagrangian. Each step the rate of deformation D and spin W come from
// the half-step velocities on the mid-step geometry x^{n+1/2}; the stress is advanced by the
// library (objective rate inside the library); the internal forces use the end-of-step
// geometry x^{n+1}. Density is the element's mass over its current volume (mean dilatation:
// one density per element). Specific internal energy of each point is integrated with the
// trapezoidal rule of the stress power, including the bulk viscosity's (docs/fem.md).
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "fem/fragments.hpp"
#include "fem/hexahedron.hpp"
#include "fem/mesh.hpp"
#include "run_support/ring_history.hpp"
#include "run_support/tracers.hpp"
#include "shared_materials/material.hpp"
#include "shared_materials/ring_load_table.hpp"

namespace ringfrag {
class Archive;
}

namespace ringfrag::fem {

/// Numerical settings of the model (case file `subsection fem`).
struct ModelSettings {
  /// Fraction of the critical time step used [-]. LS-DYNA's TSSFAC default is 0.9; fully
  /// integrated hexahedra have a higher highest frequency than one-point ones, so 0.6.
  double safety_factor = 0.6;
  /// Bulk viscosity q = rho l (Q2 l tr(D)^2 - Q1 c tr(D)) in compression; LS-DYNA defaults
  /// (*CONTROL_BULK_VISCOSITY: Q1 = 0.06, Q2 = 1.5).
  double viscosity_linear = 0.06;
  double viscosity_quadratic = 1.5;
  /// Mass-proportional damping a -= damping v [1/s]; 0 except in quasi-static checks.
  double damping = 0;
  /// Hold every node's axial (z) displacement: plane strain of a long ring.
  bool plane_strain = false;
  /// A rigid frictionless wall at z = 0 that nodes may leave but not cross (Taylor bar).
  bool rigid_wall = false;
  /// Failed points (D >= D_c) that erode an element, 1 ... kPoints (fem/erosion.hpp; LS-DYNA
  /// *MAT_ADD_EROSION NUMFIP). Default and the measurements behind it: docs/fem.md, "Erosion".
  int erosion_failed_points = 1;
  /// A driven bore (the expanding-tube check, cases/verify_expanding_tube.prm): > 0 moves every
  /// bore node radially outwards at this speed [m/s], reached linearly over `bore_speed_ramp`
  /// [s]. The bore's reaction pressure is then the history's bore_pressure.
  double bore_speed = 0;
  double bore_speed_ramp = 0;
  /// The element: 8 Gauss points with mean dilatation (false), or one point, the uniform-strain
  /// element with viscous hourglass control (true; Flanagan & Belytschko 1981, LS-DYNA's
  /// default solid). Decision and measurements: docs/fem.md, "Element".
  bool one_point = false;
  /// Hourglass coefficient of the one-point element [-]: LS-DYNA *HOURGLASS QM default 0.1.
  double hourglass_coefficient = 0.1;
};

/// Pressure [Pa] on a bore face at time t [s], given the face centre now and at t = 0 [m].
using SurfacePressure =
    std::function<double(double time, const Vector3& centre, const Vector3& initial_centre)>;

/// Pressure [Pa, compression positive] on an end face at time t [s] whose centre is now at radius
/// r [m], on the lower (z = 0, upper = false) or the upper end of the initial ring.
using EndPressure = std::function<double(double time, double radius, bool upper)>;

/// Global (all-rank) measures of the ring at one instant; columns of history.csv.
struct RingMeasures {
  /// The columns both solvers write (run_support/ring_history.hpp), over the non-eroded mesh;
  /// failed_mass_fraction is the eroded mass fraction, internal_energy includes that of eroded
  /// elements, frozen at erosion, and the mid-wall hoop stress is the mean over the points of
  /// the elements whose centroid lies in the mid-wall third.
  RingHistory ring;
  double external_work = 0;  ///< of the bore pressure since t = 0 [J]
  double damping_work = 0;   ///< dissipated by the damping and the wall's impacts [J]
  double bore_pressure = 0;  ///< mean over the bore's loaded area [Pa]
  double bore_force = 0;     ///< total of the bore faces' |force| [N]
  double outer_radius = 0;   ///< mean radius of the outer surface's faces [m]
  double length = 0;         ///< axial extent of the non-eroded mesh [m]
  double max_radius = 0;     ///< largest node radius of the non-eroded mesh [m]
};

/// One quadrature point's data for output (points.csv).
struct PointSample {
  Vector3 position;
  double hoop_stress, radial_stress, axial_stress, plastic_strain, temperature, damage;
};

/// Wall time [s] spent in the parts of a step (summary.json's profile). `elements` includes
/// `material_update` (the library's stress updates at the points).
struct StepProfile {
  double elements = 0, material_update = 0, communication = 0;
};

class ExplicitModel {
 public:
  ExplicitModel(MPI_Comm comm, const MeshData& mesh, const Material& material,
                ModelSettings settings, SurfacePressure bore_pressure,
                Vector3 initial_velocity = Vector3::Zero());

  /// Advances one central-difference step. Throws std::runtime_error on a blow-up (NaN,
  /// time step below the floor), naming the step, time and element.
  void step();

  double time() const { return time_; }
  double time_step() const { return stable_time_step_; }
  long steps() const { return steps_; }
  unsigned long n_elements() const { return n_elements_global_; }
  unsigned long n_eroded() const;                ///< all ranks
  unsigned long n_eroded_by_distortion() const;  ///< inverted (det J <= 0); the rest by failure
  /// Energy dissipated by the hourglass control, all ranks [J] (0 with 8 points).
  double hourglass_work() const;
  double first_erosion_time() const;  ///< all ranks; -1 if none
  double total_mass() const { return total_mass_; }

  RingMeasures measure() const;
  const StepProfile& profile() const { return profile_; }
  /// This rank's elements as the fragment search takes them (fem/fragments.hpp).
  std::vector<ElementPiece> element_pieces() const;
  /// Quadrature-point samples of this rank's non-eroded elements.
  std::vector<PointSample> point_samples() const;
  /// A tracer's member on this rank (run_support/tracers.hpp): a quadrature point by its
  /// element's coarse cell number and its index, and its weight m_q W [kg].
  struct TracerMember {
    unsigned cell = 0;
    int point = 0;
    int tracer = 0;
    double weight = 0;
  };
  /// The quadrature points of this rank's elements within 2 l of each target in the initial
  /// configuration (l: the filter length [m]), sorted by cell.
  std::vector<TracerMember> tracer_members(const std::array<TracerTarget, kTracers>& targets,
                                           double l) const;
  /// The current states of this rank's members (an eroded element's points are left out).
  std::vector<TracerRecord> tracer_records(const std::vector<TracerMember>& members) const;
  /// Mesh in the current configuration: `dir/mesh_NNNN.pvtu` (+ .vtu per rank), eroded
  /// elements left out; returns the .pvtu name.
  std::string write_mesh(const std::string& dir, unsigned int index) const;

  /// Loads the end faces from the next force evaluation on: p along the axis into the ring over
  /// each face's current axial projection (the products' load recorded by the SPH ring on its
  /// charge, docs/fem.md "Loading (c)").
  void set_end_pressure(EndPressure end_pressure) { end_pressure_ = std::move(end_pressure); }
  /// Gives every node the velocity v(X) at its initial position X (a rigid spin, say, which the
  /// constructor's uniform velocity cannot give). Before the first step only (std::logic_error
  /// after it).
  void set_initial_velocity(const std::function<Vector3(const Vector3& x)>& v);
  /// The recorded ring load (shared_materials/ring_load_table.hpp): each node of a live element
  /// receives its share of the element's mass (the lumped row sum) times g, g the mean over the
  /// recording's cells weighted by their shares of the element's initial (r, z) extent, radial
  /// along the node's current radius; in addition to the surface loads.
  void set_recorded_load(std::shared_ptr<const RecordedRingLoad> load);

  /// Saves or restores this rank's state (fem/checkpoint.cpp; no communication). After
  /// restoring, every rank calls finish_restore() (the ghost values; collective).
  void transfer(Archive& archive);
  void finish_restore();

 private:
  struct Element;
  void setup(const MeshData& mesh, Vector3 initial_velocity);
  void create_mesh(const MeshData& mesh);
  void create_vectors();
  Element create_element(const dealii::DoFHandler<3>::active_cell_iterator& cell,
                         const std::vector<dealii::types::global_dof_index>& dofs,
                         const Vector3& initial_velocity);
  /// Internal and external nodal forces at the current configuration; with dt > 0 the points'
  /// stresses are first advanced over dt. Sets the next stable time step.
  void compute_forces(bool advance_material, double dt);
  /// One element's forces (and, with dt > 0, its points' update); returns its critical step.
  double update_element(Element& e, double dt);
  void advance_points(Element& e, const HexGeometry& mid, const std::array<Tensor3, kPoints>& rate,
                      const std::array<Tensor3, kPoints>& spin, double dilatation, double density,
                      double length, double dt);
  void erode(Element& e, bool by_distortion);
  void apply_bore_pressure(const Element& e, const NodeVectors& x);
  struct BoreLoad {
    double pressure, area;  ///< [Pa], loaded area [m^2]
    Vector3 force;          ///< [N]
  };
  BoreLoad bore_load(const Element& e, const NodeVectors& x, int face) const;
  using Vector = dealii::LinearAlgebra::distributed::Vector<double>;
  NodeVectors gather(const Vector& field, const Element& e) const;
  /// Node positions X + u.
  NodeVectors positions(const Element& e) const;
  /// Plane strain and the rigid wall act on the half-step axial velocity v of dof i (before:
  /// its previous value) before the drift over dt.
  void constrain_axial(unsigned i, double before, double& v, double dt);
  /// Driven bore: sets the half-step velocity of the bore nodes to the prescribed one and
  /// books the force that takes and its work (dt_mean: the velocity update's step).
  void drive_bore(double dt_mean, double dt);
  /// The locally owned bore nodes (x and y dof) of a driven bore.
  void find_driven_nodes();
  /// bore_pressure and bore_force of a driven bore: the reaction (all ranks).
  void driven_bore_measures(RingMeasures& m) const;

  MPI_Comm comm_;
  const Material& material_;
  ModelSettings settings_;
  SurfacePressure bore_pressure_;
  EndPressure end_pressure_;  ///< none: free end faces
  void apply_end_pressure(const Element& e, const NodeVectors& x);
  std::shared_ptr<const RecordedRingLoad> recorded_load_;  ///< none: no body load
  void apply_recorded_load(const Element& e, const NodeVectors& x);

  dealii::parallel::distributed::Triangulation<3> triangulation_;
  dealii::FESystem<3> fe_;
  dealii::DoFHandler<3> dof_handler_;
  Vector reference_, displacement_, velocity_, internal_force_, external_force_, mass_;
  Vector exposed_;  ///< 1 on nodes the products reach (the bore's, and those of eroded loaded
                    ///< elements)
  bool exposure_changed_ = false;
  /// Sums the exposure over ranks and recomputes every element's loaded faces.
  void share_exposure();
  mutable Vector whole_step_velocity_;  ///< v^{n+1} for the measures
  void update_whole_step_velocity() const;
  std::vector<unsigned char> dof_component_;  ///< 0, 1, 2 per local (owned + ghost) dof

  struct Element {
    std::array<unsigned int, 3 * kNodes> dofs;  ///< local indices, node-major (3 v + d)
    unsigned int active_cell_index;
    unsigned int cell_index;                 ///< coarse cell number (seeds, messages)
    double mass;                             ///< rho0 V0 [kg]
    std::array<double, kPoints> point_mass;  ///< rho0 w_q det J0_q [kg]
    std::array<double, kNodes> node_mass;  ///< the element's share of each node's lumped mass [kg]
    std::array<double, 4> initial_extent;  ///< r_min, r_max, z_min, z_max of the nodes at t = 0 [m]
    /// The recorded load's cells this element's material started in, with their shares.
    std::vector<RecordedRingLoad::CellWeight> load_shares;
    std::array<MaterialState, kPoints> state;
    std::array<Tensor3, kPoints> stress;        ///< Cauchy stress incl. bulk viscosity [Pa]
    std::array<double, kPoints> energy;         ///< specific internal energy [J/kg]
    std::vector<int> bore_faces, outer_faces;   ///< faces on the initial bore / outer surface
    std::array<std::vector<int>, 2> end_faces;  ///< faces on the initial lower / upper end
    std::vector<int> loaded_faces;  ///< faces the bore pressure acts on (bore, or exposed)
    std::array<Vector3, 6> initial_face_centre;
    std::array<double, 6> initial_face_area;  ///< [m^2]
    double sound_speed = 0;                   ///< largest of the points' in the last update [m/s]
    std::array<std::int64_t, 6> neighbours;   ///< face neighbours' coarse cell numbers, -1: none
    bool eroded = false;
  };
  std::vector<Element> elements_;
  /// Driven bore: each locally owned bore node's (x dof, y dof), and the radial force [N] the
  /// drive applied to it in the last step.
  std::vector<std::array<unsigned, 2>> driven_nodes_;
  std::vector<double> drive_force_;

  double time_ = 0, stable_time_step_ = 0, previous_time_step_ = 0;
  double external_work_ = 0, damping_work_ = 0, total_mass_ = 0;
  double hourglass_work_ = 0;  ///< dissipated by the hourglass forces (also in damping_work_) [J]
  int points_ = kPoints;       ///< material points per element: 8, or 1 (one_point)
  /// The element's geometry for its integration rule (hex_geometry or uniform_strain_geometry).
  HexGeometry geometry(const NodeVectors& x) const;
  /// Where point q of an element with nodes at x lies (the one-point element's: its centroid).
  Vector3 point_location(const NodeVectors& x, int q) const;
  /// Point q of element e, its nodes at x.
  PointSample sample(const Element& e, const NodeVectors& x, int q) const;
  double first_erosion_time_ = -1;
  long steps_ = 0;
  long limiting_element_ = -1;  ///< coarse cell setting the last time step
  StepProfile profile_;         ///< wall time of the parts of the steps
  unsigned long n_elements_global_ = 0, n_distorted_ = 0;
};

}  // namespace ringfrag::fem
