// Particle storage: one array per field (structure of arrays), all fields indexed alike.
//
// Entries [0, n_real) are the simulated particles; [n_real, size) are ghost copies made by the
// boundary conditions (periodic images, wall mirrors), rebuilt every step and never integrated.
// Vectors have the scene's dimension; tensors are always 3x3 (the constitutive seam is 3D: a
// 1D scene is uniaxial strain, a 2D scene plane strain).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "shared_materials/material_state.hpp"
#include "shared_materials/tensor.hpp"
#include "sph/array_growth.hpp"

namespace ringfrag::sph {

template <int dim>
using Vec = Eigen::Matrix<double, dim, 1>;

/// A point of a 1D or 2D scene as a point in space (the missing coordinates 0), as the
/// constitutive library's position-dependent fields take it.
template <int dim>
Vector3 in_space(const Vec<dim>& x) {
  Vector3 x3 = Vector3::Zero();
  x3.head<dim>() = x;
  return x3;
}

/// Role of a particle in fragment detection and ring diagnostics.
enum class Role : std::uint8_t { ring = 0, explosive = 1, other = 2 };

template <int dim>
struct Particles {
  // Kinematics
  std::vector<Vec<dim>> position;      ///< [m]
  std::vector<Vec<dim>> velocity;      ///< [m/s]
  std::vector<Vec<dim>> acceleration;  ///< [m/s^2]
  // Conserved and thermodynamic state
  std::vector<double> mass;                      ///< [kg]
  std::vector<double> density;                   ///< [kg/m^3]
  std::vector<double> density_rate;              ///< [kg/(m^3 s)]
  std::vector<double> specific_energy;           ///< specific internal energy [J/kg]
  std::vector<double> energy_rate;               ///< [W/kg]
  std::vector<double> smoothing_length;          ///< h [m]
  std::vector<double> pressure;                  ///< [Pa]
  std::vector<double> sound_speed;               ///< longitudinal [m/s]
  std::vector<Tensor3> stress;                   ///< Cauchy [Pa]
  std::vector<Tensor3> artificial_stress;        ///< R_a of Gray et al. 2001 [Pa m^6/kg^2]
  std::vector<Tensor3> velocity_gradient;        ///< L = grad v, padded to 3x3 [1/s]
  std::vector<ringfrag::MaterialState> history;  ///< constitutive history (the seam's state)
  // Identity
  std::vector<int> material;             ///< index into the scene's material list
  std::vector<Role> role;                ///< ring / explosive / other
  std::vector<std::uint64_t> id;         ///< global id (initial-damage hash, output)
  std::vector<std::uint8_t> active;      ///< 0: removed from the simulation (left the domain)
  std::vector<std::uint8_t> fixed;       ///< 1: held in place (clamped support), never moves
  std::vector<int> ghost_source;         ///< for ghosts: the real particle copied; -1 for real ones
  std::vector<double> surface_area;      ///< > 0 on a pressure-loaded surface [m^(dim-1)]
  std::vector<Vec<dim>> surface_normal;  ///< outward unit normal of the loaded surface
  std::vector<Vec<dim>> initial_position;  ///< where the scene put it [m] (failures.csv)
  // Total-Lagrangian bonds (sph/total_lagrangian.hpp): two intact particles of one
  // total-Lagrangian material are bonded when their initial places are within the initial
  // support, |X_a - X_b| < h0_a + h0_b.
  std::vector<double> reference_volume;            ///< V0 = m / rho at creation [m^3]
  std::vector<double> reference_smoothing_length;  ///< h0, h at creation [m]
  /// Half the longest current bond, with a margin (0 without bonds): the neighbour search
  /// reaches max(h, bond_reach), so that every bond stays a neighbour however far it stretches [m]
  std::vector<double> bond_reach;
  std::vector<std::uint8_t> bonded;           ///< 1: intact particle of a total-Lagrangian material
  std::vector<Tensor3> deformation_gradient;  ///< F of its bonds (identity without) [-]
  /// P K^-T: the first Piola-Kirchhoff stress J sigma F^-T times the inverse transpose of the
  /// bonds' kernel-gradient correction, what the bond forces read of each end [Pa]
  std::vector<Tensor3> bond_stress;
  /// L = M^-1 of the `momentum correction`: the inverse kernel moment over every neighbour in a
  /// free-surface layer (identity inside, where other materials fill the support, and without
  /// the option); the momentum equation's pairs of one material read grad W as L^T grad W [-]
  std::vector<Tensor3> kernel_correction;

  std::size_t n_real = 0;
  /// Whether the ghosts carry the bonds' F, P K^-T and initial positions (a scene with
  /// total-Lagrangian materials); set before the first ghost is made.
  bool ghosts_carry_bonds = true;
  /// Whether the ghosts carry the velocity gradient (a material with the `viscosity
  /// reconstruction`, whose pair viscosity reads both particles' gradients); set likewise.
  bool ghosts_carry_velocity_gradient = false;
  /// Real particles and ghosts. The real particles' own arrays (for_each_own_field) have n_real
  /// entries, every other array size().
  std::size_t size() const { return position.size(); }

  /// Appends one real particle with zeroed rates (ghosts must be removed first).
  void add(const Vec<dim>& x, const Vec<dim>& v, double m, double rho, double e, double h,
           int material_index, Role r, std::uint64_t global_id,
           const ringfrag::MaterialState& state) {
    position.push_back(x);
    velocity.push_back(v);
    acceleration.push_back(Vec<dim>::Zero());
    mass.push_back(m);
    density.push_back(rho);
    density_rate.push_back(0);
    specific_energy.push_back(e);
    energy_rate.push_back(0);
    smoothing_length.push_back(h);
    pressure.push_back(0);
    sound_speed.push_back(0);
    stress.push_back(Tensor3::Zero());
    artificial_stress.push_back(Tensor3::Zero());
    velocity_gradient.push_back(Tensor3::Zero());
    history.push_back(state);
    material.push_back(material_index);
    role.push_back(r);
    id.push_back(global_id);
    active.push_back(1);
    fixed.push_back(0);
    ghost_source.push_back(-1);
    surface_area.push_back(0);
    surface_normal.push_back(Vec<dim>::Zero());
    initial_position.push_back(x);
    reference_volume.push_back(m / rho);
    reference_smoothing_length.push_back(h);
    bond_reach.push_back(0);
    bonded.push_back(0);
    deformation_gradient.push_back(Tensor3::Identity());
    bond_stress.push_back(Tensor3::Zero());
    kernel_correction.push_back(Tensor3::Identity());
    n_real = position.size();
  }

  /// Drops the ghosts (entries beyond n_real).
  void remove_ghosts() {
    for_each_ghost_field([this](auto& field) { field.resize(n_real); });
  }

  /// Appends `count` ghost slots: zero entries (Eigen's set to zero) in the arrays ghosts have.
  void add_ghost_slots(std::size_t count) {
    const std::size_t n = size() + count;
    for_each_ghost_field([n](auto& field) { grow_zeroed(field, n); });
  }

  /// Appends a copy of particle i (real or a ghost) as a ghost (the caller then transforms it).
  std::size_t add_ghost(std::size_t i) {
    const std::size_t g = size();
    add_ghost_slots(1);
    copy(i, g);
    ghost_source[g] = static_cast<int>(i);
    return g;
  }

  /// Copies the fields a ghost has (for_each_ghost_field) of particle `from` into slot `to`.
  void copy(std::size_t from, std::size_t to) {
    for_each_ghost_field([from, to](auto& field) { field[to] = field[from]; });
  }

  /// Reorders the real particles: new slot k holds old particle order[k] (cell sorting,
  /// migration), in place, no ghosts present. An ascending `order` (migration and the first
  /// partition keep a subset in its order) compacts each field forward; any other must be a
  /// permutation of all n_real particles (the cell sort) and is applied by following its
  /// cycles. No field is copied: a copy of the whole set would double the particles' memory for
  /// the moment, and a new array for each field would leave the ghosts appended next to fault
  /// in fresh pages (every rebuild of a distributed run migrates).
  void permute(const std::vector<std::size_t>& order) {
    const bool ascending = std::is_sorted(order.begin(), order.end());
    if (!ascending && order.size() != n_real) {
      throw std::invalid_argument("Particles::permute: a reordering must keep every particle");
    }
    std::vector<std::uint8_t> placed(ascending ? 0 : order.size());
    for_each_field([&](auto& field) {
      if (ascending) {
        for (std::size_t k = 0; k < order.size(); ++k) field[k] = field[order[k]];  // order[k] >= k
      } else {
        std::fill(placed.begin(), placed.end(), 0);
        for (std::size_t start = 0; start < order.size(); ++start) {
          if (placed[start]) continue;
          const auto first = field[start];
          std::size_t k = start;
          for (; order[k] != start; k = order[k]) {
            field[k] = field[order[k]];
            placed[k] = 1;
          }
          field[k] = first;
          placed[k] = 1;
        }
      }
      field.resize(order.size());
    });
    n_real = order.size();
  }

  /// Resizes every array to n real particles (no ghosts may be present). New entries are
  /// value-initialised, Eigen's set to zero.
  void resize(std::size_t n) {
    const std::size_t old = size();
    for_each_field([n](auto& field) { grow_zeroed(field, n); });
    for (std::size_t i = old; i < n; ++i) ghost_source[i] = -1;  // new entries are not ghosts
  }

  /// Whether every array has its size: for_each_own_field's n_real, the others size().
  bool consistent() const {
    bool ok = n_real <= size();
    auto& self = const_cast<Particles&>(*this);
    self.for_each_ghost_field([&](auto& field) { ok = ok && field.size() == size(); });
    self.for_each_own_field([&](auto& field) { ok = ok && field.size() == n_real; });
    return ok;
  }

  /// Calls f(field) for every per-particle array (the same order on every process: particle
  /// records for migration between ranks are packed in this order).
  template <class F>
  void for_each_field(F&& f) {
    for_each_ghost_field(f);
    for_each_own_field(f);
  }

  /// The arrays ghosts have too: what a neighbour is read for (sph/parallel, the pair loops),
  /// and the identity and flags.
  template <class F>
  void for_each_ghost_field(F&& f) {
    f(position), f(velocity), f(mass), f(density), f(smoothing_length), f(sound_speed);
    f(stress), f(artificial_stress), f(material), f(role), f(id), f(active);
    f(fixed), f(ghost_source), f(surface_area), f(reference_volume);
    f(reference_smoothing_length), f(bond_reach), f(bonded), f(kernel_correction);
    if (ghosts_carry_bonds) f(initial_position), f(deformation_gradient), f(bond_stress);
    if (ghosts_carry_velocity_gradient) f(velocity_gradient);
  }

  /// The arrays of the real particles only (n_real entries): their rates, pressure, velocity
  /// gradient, constitutive history and surface normal, read of the particle itself only (the
  /// tracers read each member on its own rank, sph/scene_outputs.cpp); without bonds
  /// also the bonds' fields and the initial position; the velocity gradient only where no
  /// material reconstructs its viscosity (ghosts_carry_velocity_gradient). A ghost of the 1:1 or
  /// 10:1 ring without them holds 480 bytes less (issue 18: a rank's ghosts are a third of its
  /// particles at 4 ranks).
  template <class F>
  void for_each_own_field(F&& f) {
    f(acceleration), f(density_rate), f(specific_energy), f(energy_rate), f(pressure);
    f(history), f(surface_normal);
    if (!ghosts_carry_bonds) f(initial_position), f(deformation_gradient), f(bond_stress);
    if (!ghosts_carry_velocity_gradient) f(velocity_gradient);
  }

  /// How far the neighbour search reaches for particle i: h, or further for a stretched bond.
  double search_radius(std::size_t i) const { return std::max(smoothing_length[i], bond_reach[i]); }

 private:
  /// field.resize(n) (resize_keeping), new entries value-initialised and Eigen's set to zero
  /// (its default constructor leaves them undefined).
  template <class T>
  static void grow_zeroed(std::vector<T>& field, std::size_t n) {
    const std::size_t before = field.size();
    resize_keeping(field, n);
    if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>) {
      for (std::size_t i = before; i < n; ++i) field[i].setZero();
    }
  }
};

}  // namespace ringfrag::sph
