// The neighbour sums of Eq. 1 for one particle, written so that the loop over its neighbours
// vectorises: SIMD across the neighbours of particle a (AVX2/AVX-512 lanes hold different b),
// gathers by neighbour index from plain arrays, arithmetic without branches, reductions into
// scalars. The sums and the order of their terms depend only on the particle and its neighbour
// list, never on the thread count.
//
// The sums are compiled in their own file (pair_sums.cpp) with reassociation allowed, which is
// what lets GCC vectorise their reductions; see the comment there.
//
// The artificial-stress terms (Gray, Monaghan & Swift 2001) are not in these loops: they need a
// square root and a kernel ratio per pair, and only the steel in tension has them; the loops
// count the neighbours with R_b != 0 so that the caller adds them where needed.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "sph/kernel.hpp"

namespace ringfrag::sph {

/// Read-only views of the per-particle arrays (real particles and ghosts) and of the neighbour
/// list that the sums gather from.
template <int dim>
struct PairInputs {
  const double* position;                ///< dim per particle [m]
  const double* velocity;                ///< dim per particle [m/s]
  const double* mass;                    ///< [kg]
  const double* density;                 ///< [kg/m^3]
  const double* smoothing_length;        ///< h [m]
  const double* sound_speed;             ///< [m/s]
  const double* volume;                  ///< m / rho [m^3]
  const double* viscosity_linear;        ///< alpha of the particle's material [-]
  const double* viscosity_quadratic;     ///< beta of the particle's material [-]
  const int* material;                   ///< material index
  const double* artificial_stress_flag;  ///< 1 where R != 0, else 0
  const double* stress_over_rho2;        ///< sigma / rho^2, 9 per particle (3x3 column-major)
  const double* pressure_over_rho2;      ///< p / rho^2 (the stress of a fluid is -p I)
  const double* artificial_stress;       ///< R of Gray et al. 2001, 9 per particle [Pa m^6/kg^2]
  KernelType kernel;                     ///< for the artificial stress' W(r) / W(dx)
  double particle_spacing;               ///< dx [m]
  /// Weight of the artificial stress' pair term between two materials (1: as within one, the
  /// default; 0: only between particles of the same material, docs/sph.md "The dust") [-]
  double artificial_stress_across_materials = 1.0;
  /// Pairs of particles of two materials in the volume form, V_a V_b (sigma_a + sigma_b) grad W
  /// = m_a m_b (sigma_a + sigma_b) / (rho_a rho_b) grad W, instead of Eq. 1's m_a m_b (sigma_a /
  /// rho_a^2 + sigma_b / rho_b^2) grad W, with the energy equation of that form (docs/sph.md,
  /// "The gas")
  bool interface_volume_form = false;
  /// Pairs of two materials exchange only pressure: each side's stress there is -max(p, 0) I
  /// (docs/sph.md, "The gas"); contact_pressure_over_rho2 holds max(p, 0) / rho^2
  bool interface_pressure_contact = false;
  const double* contact_pressure_over_rho2 = nullptr;
  /// sigma L^T / rho^2 per particle (9, column-major) with L its `kernel_correction`: what a
  /// pair of one material reads in the momentum equation with the `momentum correction`
  /// (nullptr: off, Eq. 1's sigma / rho^2 for every pair)
  const double* corrected_stress_over_rho2 = nullptr;
  /// The velocities the viscosity's approach rate mu_ab reads in work_sums (those of the force
  /// evaluation whose work is summed; `velocity` then holds the work velocity), dim per particle
  /// [m/s]; unused elsewhere
  const double* viscosity_velocity = nullptr;
  /// The viscosity reconstruction (MaterialNumerics::viscosity_reconstruction): 1 per particle
  /// whose material has it, else 0, and the velocity gradients L the pairs of two such particles
  /// read (9 per particle, 3x3 column-major); nullptr: Monaghan 1992's Pi_ab for every pair
  const double* viscosity_reconstruction = nullptr;
  const double* velocity_gradient = nullptr;
  const std::uint32_t* neighbour;  ///< neighbour list: entries [begin(a), end(a))
  /// (dW/dr)/r at h_ab per entry [1/m^(dim+2)], in float (docs/sph.md, "Memory per pair")
  const float* gradient_factor;
};

/// The rates loop of particle a: sums that give L, d rho/dt and de/dt.
template <int dim>
struct RateSums {
  /// sum m_b (v_b - v_a)_i grad_j W (energy, Eq. 1); of a fluid (no strength: sigma = -p I)
  /// only the trace, as trace / dim on the diagonal
  double weighted[dim][dim] = {};
  /// the same material's share of `weighted` (solids only: the momentum correction's energy)
  double own_weighted[dim][dim] = {};
  double velocity_sum[dim][dim] = {};  ///< sum V_b (v_b - v_a)_i grad_j W, same material
  double moment[dim][dim] = {};        ///< -sum V_b (x_a - x_b)_i grad_j W, same material
  /// the same over every neighbour: ~ I where other materials fill the support, = moment at a
  /// free surface (solids only: the divergence correction)
  double filled_moment[dim][dim] = {};
  double divergence = 0;  ///< sum V_b (v_b - v_a) . grad W, all neighbours
  /// Laplacian of the density from the same material's neighbours (Brookshaw 1985),
  /// 2 sum V_b (rho_a - rho_b) x_ab . grad W / r^2 [kg/m^5] (solids only: density diffusion)
  double density_laplacian = 0;
  double viscous_heating = 0;  ///< 1/2 sum m_b Pi_ab (v_a - v_b) . grad W
  double max_mu = 0;           ///< max |mu_ab| (time step)
  /// sum m_b (v_b - v_a) . grad W over the other materials' neighbours when they exchange only
  /// pressure (then `weighted` holds the own material's)
  double other_work = 0;
  int artificial_stress_neighbours = 0;
  int other_material_neighbours = 0;  ///< neighbours of another material (solids only)
};

/// The forces loop of particle a: dv_a/dt = S_a sum_b m_b grad W + sum_b m_b (S_b - Pi I) grad W.
template <int dim>
struct ForceSums {
  double mass_gradient[dim] = {};  ///< sum m_b grad_a W_ab
  double acceleration[dim] = {};   ///< sum m_b (S_b - Pi_ab I) grad_a W_ab
  /// the other materials' share of mass_gradient when they exchange only pressure (then
  /// mass_gradient holds the own material's)
  double other_mass_gradient[dim] = {};
  int artificial_stress_neighbours = 0;
};

/// Sums of the rates loop over the neighbours [begin, end) of particle a. `solid`: also the
/// same-material velocity gradient and the correction moment (strength materials only; a
/// fluid's update needs only the divergence).
template <int dim, bool solid>
RateSums<dim> rate_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                        std::size_t end);

/// The kinematic sums of rate_sums only (velocity_sum, moment, filled_moment, divergence,
/// density_laplacian, max_mu and the neighbour counts): the rates of the compatible energy
/// equation, whose energy comes from work_sums; the energy members are not set.
template <int dim, bool solid>
RateSums<dim> kinematic_rate_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                  std::size_t end);

/// The energy sums of rate_sums (weighted, own_weighted for a solid, other_work, viscous_heating)
/// with the work velocity `in.velocity` and Pi_ab from `in.viscosity_velocity`: the work the
/// pair forces of one evaluation do on particle a over a time in which the particles move by
/// `velocity` times that time (docs/sph.md, "The compatible energy equation"). The other
/// members are not set.
template <int dim, bool solid>
RateSums<dim> work_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                        std::size_t end);

/// Sums of the forces loop over the neighbours [begin, end) of particle a.
template <int dim>
ForceSums<dim> force_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                          std::size_t end);

/// The same with the momentum correction (in.corrected_stress_over_rho2 set): the pairs of a's
/// own material read sigma_b L_b^T / rho_b^2, and mass_gradient is the own material's share
/// (a's own term is then sigma_a L_a^T / rho_a^2 mass_gradient + sigma_a / rho_a^2
/// other_mass_gradient), other_mass_gradient the other materials'.
template <int dim>
ForceSums<dim> corrected_force_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                    std::size_t end);

/// The same sums for a fluid particle all of whose neighbours are of its own material and carry
/// no artificial stress (the bulk of the explosive products): alpha and beta are the particle's
/// own, the stress is -p I, and there is nothing to count. Fewer gathered values per neighbour
/// (11 instead of 15-21) is what makes these faster.
template <int dim>
RateSums<dim> uniform_fluid_rate_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                      std::size_t end);
/// kinematic_rate_sums and work_sums for such a particle.
template <int dim>
RateSums<dim> uniform_fluid_kinematic_rate_sums(const PairInputs<dim>& in, std::size_t a,
                                                std::size_t begin, std::size_t end);
template <int dim>
RateSums<dim> uniform_fluid_work_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                      std::size_t end);
template <int dim>
ForceSums<dim> uniform_fluid_force_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                        std::size_t end);

/// The artificial-stress terms of particle a (Gray, Monaghan & Swift 2001, n = 4), for a particle
/// that has R_a != 0 or a neighbour with R_b != 0 (pairs with R_a + R_b = 0 add exactly 0):
/// the energy rate 1/2 sum_b m_b f_ab^4 (v_b - v_a) . (R_a + R_b) grad W, and the acceleration
/// sum_b m_b f_ab^4 (R_a + R_b) grad W, with f_ab = W(r_ab, h_ab) / W(dx, h_ab).
template <int dim>
double artificial_stress_heating(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                 std::size_t end);
template <int dim>
ForceSums<dim> artificial_stress_acceleration(const PairInputs<dim>& in, std::size_t a,
                                              std::size_t begin, std::size_t end);

}  // namespace ringfrag::sph
