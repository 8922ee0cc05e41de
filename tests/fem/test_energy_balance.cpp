// The energy balance of the explicit model (fem/model.hpp) on a few hundred elements of elastic
// steel, against a hand calculation and the conservation law KE + IE = E0 + W_ext (docs/fem.md,
// "Energy"). The defect these tests were written for: the rate of deformation was formed in
// place, D = 0.5 (L + L^T) with Eigen's lazy transpose reading the half-written D, so D was not
// symmetric, D_ij = sym(L)_ij + W_ij / 2 for i < j; the stress power sigma : D then differed from
// the nodal forces' power by an amount that did not shrink with the time step (the 1:1 ring on its
// recorded load: 1.2 %, elastic 5 %), and a spinning body was strained by its spin. Found with
// it: the whole-step kinetic energy of the measures used the next step's dt, an O(dt) error.
#include <deal.II/base/mpi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "fem/mesh.hpp"
#include "fem/model.hpp"
#include "shared_materials/material.hpp"
#include "shared_materials/parameters.hpp"
#include "shared_materials/ring_load_table.hpp"

namespace ringfrag::fem {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDensity = 7800;  ///< the library's Mie-Gruneisen reference density [kg/m^3]

std::unique_ptr<Material> elastic_steel() {
  const Parameters p = Parameters::from_string(
      "subsection steel\nset eos = Mie-Gruneisen\nset hardening = elastic\nset damage = none\n"
      "end\n");
  return make_material(Scope(p, "steel"));
}

/// A cube of `cells`^3 elements of edge `side`, centred on the origin; no loaded faces.
MeshData block_mesh(int cells, double side) {
  MeshData mesh;
  const int n = cells + 1;
  const double h = side / cells;
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i)
        mesh.vertices.emplace_back(i * h - side / 2, j * h - side / 2, k * h - side / 2);
    }
  }
  for (int k = 0; k < cells; ++k) {
    for (int j = 0; j < cells; ++j) {
      for (int i = 0; i < cells; ++i) {
        std::array<unsigned, 8> cell;
        for (int v = 0; v < 8; ++v)
          cell[v] = (i + (v & 1)) + n * ((j + ((v >> 1) & 1)) + n * (k + ((v >> 2) & 1)));
        mesh.cells.push_back(cell);
      }
    }
  }
  mesh.boundary_of = [](const Vector3&) { return kOtherSurface; };
  return mesh;
}

/// Sum of m_a (x_a^2 + y_a^2) over the nodes of block_mesh [kg m^2]: each element of mass m_e
/// gives m_e / 8 to each of its corners (the row sums of a cube's consistent mass matrix).
double moment_of_inertia_z(int cells, double side) {
  const double h = side / cells, element_mass = kDensity * h * h * h;
  double sum = 0;
  for (int k = 0; k < cells; ++k) {
    for (int j = 0; j < cells; ++j) {
      for (int i = 0; i < cells; ++i) {
        for (int v = 0; v < 8; ++v) {
          const double x = (i + (v & 1)) * h - side / 2, y = (j + ((v >> 1) & 1)) * h - side / 2;
          sum += element_mass / 8 * (x * x + y * y);
        }
      }
    }
  }
  return sum;
}

struct Balance {
  double e0 = 0;  ///< initial kinetic energy [J]
  /// max |KE + IE - E0 - W_ext| over the steps / max(E0, W_ext, max KE) (summary.json's
  /// energy_error_rel)
  double worst = 0;
  RingMeasures last;      ///< at the end
  double max_stress = 0;  ///< largest |hoop|, |radial| or |axial| point stress [Pa]
};

/// Runs `model` to `end_time`, checking the balance and the stresses every step.
Balance run(ExplicitModel& model, double end_time) {
  Balance b;
  b.e0 = model.measure().ring.kinetic_energy;
  double scale = b.e0, worst = 0;
  while (model.time() < end_time) {
    model.step();
    const RingMeasures m = model.measure();
    const double e = m.ring.kinetic_energy + m.ring.internal_energy;
    scale = std::max({scale, std::fabs(m.external_work), m.ring.kinetic_energy});
    worst = std::max(worst, std::fabs(e - b.e0 - m.external_work));
    for (const PointSample& s : model.point_samples())
      b.max_stress = std::max({b.max_stress, std::fabs(s.hoop_stress), std::fabs(s.radial_stress),
                               std::fabs(s.axial_stress)});
    b.last = m;
  }
  b.worst = worst / scale;
  return b;
}

const SurfacePressure kNoPressure = [](double, const Vector3&, const Vector3&) { return 0.0; };

TEST(EnergyBalance, SpinningBlockStaysStressFreeAndKeepsItsKineticEnergy) {
  // A 2 mm cube of 2 x 2 x 2 elements set spinning rigidly at omega = 2e4 rad/s about z and
  // left free for 12 us (0.24 rad). KE0 = 1/2 omega^2 sum m r^2 by hand; only the missing
  // centripetal pull strains it: stresses below rho omega^2 s^2 = 12.5 MPa. Measured: balance
  // 1.0e-6, IE 1.3e-7 J of KE0 = 12.48 mJ, stresses 2.7 MPa. With the defect the spin
  // strained the block and stopped it: KE 0.14 mJ, IE 6 mJ at the end, 250 MPa, balance 0.50.
  const int cells = 2;
  const double side = 2e-3, omega = 2e4;
  const std::unique_ptr<Material> steel = elastic_steel();
  ExplicitModel model(MPI_COMM_WORLD, block_mesh(cells, side), *steel, ModelSettings(),
                      kNoPressure);
  model.set_initial_velocity(
      [=](const Vector3& x) { return Vector3(-omega * x[1], omega * x[0], 0); });
  const Balance b = run(model, 12e-6);
  EXPECT_NEAR(b.e0, 0.5 * omega * omega * moment_of_inertia_z(cells, side), 1e-12 * b.e0);
  EXPECT_LT(b.last.ring.internal_energy, 1e-3 * b.e0);
  EXPECT_LT(b.max_stress, kDensity * omega * omega * side * side);
  EXPECT_LT(b.worst, 1e-4);
}

/// A ring of 3 x 3 elements in section (r 10-13 mm, z 0-3 mm, 1 mm) squeezed by a recorded ring
/// load: its outer cells pulled inwards and its end cells pushed towards the mid-plane, with
/// g(t) = g0 sin^2(pi t / T) for T = 2 us (tabulated every 0.1 us), then free: the corners shear
/// and turn, as under the products' load on the 1:1 ring; 4.7 GPa. Runs to 6 us at this
/// safety factor.
Balance squeezed_ring(double safety_factor) {
  const double ri = 10e-3, ro = 13e-3, height = 3e-3, h = 1e-3, g0 = 3e8, duration = 2e-6;
  const std::vector<double> r0 = {10.5e-3, 11.5e-3, 12.5e-3}, z0 = {0.5e-3, 1.5e-3, 2.5e-3};
  std::vector<double> times, values;
  for (int i = 0; i <= 30; ++i) {
    const double t = 0.1e-6 * i, f = t < duration ? std::pow(std::sin(kPi * t / duration), 2) : 0;
    times.push_back(t);
    for (std::size_t j = 0; j < r0.size(); ++j) {
      for (std::size_t k = 0; k < z0.size(); ++k) {
        values.push_back(j == 2 ? -g0 * f : 0.0);                    // radial
        values.push_back(k == 0 ? g0 * f : k == 2 ? -g0 * f : 0.0);  // axial
      }
    }
  }
  const std::unique_ptr<Material> steel = elastic_steel();
  ModelSettings settings;
  settings.safety_factor = safety_factor;
  ExplicitModel model(MPI_COMM_WORLD, ring_mesh(ri, ro, height, h), *steel, settings, kNoPressure);
  model.set_recorded_load(std::make_shared<const RecordedRingLoad>(times, r0, z0, values));
  return run(model, 6e-6);
}

TEST(EnergyBalance, SqueezedRingBalancesItsEnergyToSecondOrderInTheStep) {
  // Central differences with the trapezoidal internal energy conserve KE + IE - W_ext to
  // O(dt^2): the imbalance must be small and fall about 4 times when the step is halved.
  // Measured (worst over the run / max(W_ext, KE)) at safety factors 0.6, 0.3, 0.15, 0.075:
  // 2.4e-3, 5.9e-4, 1.5e-4, 3.7e-5. With the defect: 2.4e-3, 6.8e-4, 7.7e-4, 7.9e-4 (a floor);
  // with the whole-step kinetic energy taken with the next step's dt instead of the one just
  // taken (the other first-order error found with it): 5.2e-3, 1.9e-3, 8.1e-4, 3.6e-4.
  const Balance coarse = squeezed_ring(0.3), fine = squeezed_ring(0.15);
  EXPECT_GT(coarse.max_stress, 1e9);  // a large load: GPa in the corners
  EXPECT_LT(coarse.worst, 1e-3);
  EXPECT_LT(fine.worst, 0.35 * coarse.worst);
  EXPECT_LT(fine.worst, 3e-4);
}

}  // namespace
}  // namespace ringfrag::fem

int main(int argc, char** argv) {
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
