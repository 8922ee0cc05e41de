// Total-Lagrangian SPH for a strength material (`<material>/sph/formulation = total
// Lagrangian`; docs/sph.md "Total-Lagrangian steel").
//
// Why: in the updated-Lagrangian SPH of Eq. 1 a particle's neighbours are whoever is within its
// current support. A ring stretched twice around (its hoop spacing 2 dx, the kernel's support
// 2.4 dx) loses its hoop neighbours whatever the damage says: it holds together only by the
// artificial stress, and its pieces come apart where the lattice puts them (issue 13). Here the
// material's neighbours are fixed at the start, like an element's nodes: two intact particles of
// the material are *bonded* when their initial places are within the initial support,
// |X_a - X_b| < h0_a + h0_b, and stay bonded however far they move, until one of them fails.
// A failed particle loses its bonds (a crack) and goes on as an updated-Lagrangian fluid particle
// with no tension; the pairs that are not bonds (steel-products, a bond's broken remains, the
// wall mirrors) keep Eq. 1's pair terms.
//
// With X the initial places, V0 the initial volumes and g_ab = grad_X W(|X_a - X_b|, h0_ab):
//   K_a  = sum_b V0_b (X_b - X_a) (x) g_ab               (kernel-gradient correction, ~ I inside)
//   F_a  = sum_b V0_b (x_b - x_a) (x) g_ab K_a^-1        (deformation gradient: exact for linear x)
//   dF_a = sum_b V0_b (v_b - v_a) (x) g_ab K_a^-1,  L_a = dF_a F_a^-1,  d rho_a/dt = -rho_a tr L_a
//   m_a dv_a/dt = sum_b V0_a V0_b (P_a K_a^-T + P_b K_b^-T) g_ab,  P = det F sigma F^-T
// The force is minus the gradient of sum_a V0_a psi(F_a), so it conserves momentum pair by pair
// and, with de_a/dt = P_a : dF_a / rho0_a = sigma_a : L_a / rho_a, energy (Bonet & Lok 1999;
// Vignjevic, Reveles & Campbell 2006). The bonds carry no Monaghan viscosity: acting on every
// approaching pair, it resisted the wall's steady isochoric thinning like a strength of its own
// (the 1:1 ring on its recorded load decelerated 19 % more than the FE to 60 us); a bulk
// viscosity on the particle's compression, as in the FE, captures the shocks instead:
//   q = rho l (Q2 l tr(L)^2 - Q1 c tr(L)) for tr L < 0, l = (m / rho)^(1/dim)   (LS-DYNA).
// Zero-energy modes of the collocated sums (the SPH "hourglass", a particle oscillating against
// its neighbours with F unchanged) are resisted by Ganzenmueller's (2015) pair force on the
// difference between where F_a puts b and where b is:
//   f_a^HG = -1/2 alpha sum_b V0_a V0_b W0_ab / |X_ab|^2 M_ab (delta_ab^a + delta_ba^b)
//   x_ab/|x_ab|, delta_ab^a = (F_a X_ab - x_ab) . x_ab / |x_ab|,  X_ab = X_b - X_a,  x_ab = x_b -
//   x_a,
// with M_ab the mean P-wave modulus rho c^2 of the two (Ganzenmueller uses Young's modulus).
#pragma once

#include <cstdint>
#include <vector>

#include "sph/crack_surface.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_sums.hpp"
#include "sph/particles.hpp"

namespace ringfrag::sph {

/// Whether particles a and b are bonded (b a real particle or another rank's: not a wall mirror
/// or periodic image, which the caller excludes).
/// `cracks`: the failed particles that cut bonds (sph/crack_surface.hpp), none if null.
template <int dim>
bool bonded_pair(const Particles<dim>& p, std::size_t a, std::size_t b,
                 const CrackSurface<dim>* cracks = nullptr) {
  if (!(p.bonded[a] && p.bonded[b]) || p.material[a] != p.material[b]) return false;
  const double reach = p.reference_smoothing_length[a] + p.reference_smoothing_length[b];
  const Vec<dim>&xa = p.initial_position[a], &xb = p.initial_position[b];
  if ((xa - xb).squaredNorm() >= reach * reach) return false;
  return cracks == nullptr || !cracks->cuts(xa, xb);
}

/// One bond of a particle, as its rates and forces read it.
template <int dim>
struct Bond {
  std::uint32_t other;      ///< the particle at the other end (index, ghosts included)
  Vec<dim> gradient;        ///< g_ab = grad_{X_a} W(|X_a - X_b|, h0_ab) [1/m^(dim+1)]
  double hourglass_weight;  ///< W(|X_ab|, h0_ab) / |X_ab|^2 [1/m^(dim+2)]
};

/// What one bonded particle's bonds give in the rates loop.
struct BondRates {
  Tensor3 deformation_gradient = Tensor3::Identity();  ///< F (dim block; identity beyond)
  Tensor3 velocity_gradient = Tensor3::Zero();         ///< L = dF F^-1
  double longest_bond = 0;                             ///< max |x_b - x_a| [m]
  /// det F <= 0 or a stretch of F below 0.2: the particle is torn out of its body
  bool torn = false;
};

/// What one bonded particle's bonds give in the forces loop [m/s^2].
template <int dim>
struct BondAccelerations {
  Vec<dim> stress = Vec<dim>::Zero();     ///< the bonds' stress terms
  Vec<dim> hourglass = Vec<dim>::Zero();  ///< the hourglass control
};

/// The bonds of the real particles at the current neighbour lists, and the lists of their other
/// neighbours (the pairs that keep Eq. 1's terms). Rebuilt every step after the neighbour
/// selection: a bond is dropped the step one of its ends fails.
template <int dim>
class BondNetwork {
 public:
  /// Splits the neighbour lists of every bonded real particle into bonds and other pairs, with
  /// the kernel-gradient correction K^-1 of each. Neighbours from first_boundary_ghost on (wall
  /// mirrors, periodic images) are never bonds. `gradient_factor`: the lists' current (dW/dr)/r.
  /// `cracks`: the failed particles that cut bonds, none if null.
  void build(const Particles<dim>& p, const NeighbourSearch<dim>& search,
             const float* gradient_factor, std::size_t first_boundary_ghost,
             const Kernel<dim>& kernel, const CrackSurface<dim>* cracks = nullptr);

  std::size_t bonds_begin(std::size_t a) const { return bond_offset_[a]; }
  std::size_t bonds_end(std::size_t a) const { return bond_offset_[a + 1]; }
  const Bond<dim>& bond(std::size_t k) const { return bonds_[k]; }
  /// K_a^-1 (identity beyond the dim block); `detached(a)`: K_a singular (too few bonds left
  /// around a to define F: the particle is cut out of its body).
  const Tensor3& correction_inverse(std::size_t a) const { return correction_inverse_[a]; }
  bool detached(std::size_t a) const { return detached_[a] != 0; }

  /// `in` with the lists of the pairs that are not bonds; a bonded particle's entries there are
  /// [others_begin(a), others_end(a)), any other particle's are its entries in `in`.
  PairInputs<dim> others(PairInputs<dim> in) const;
  std::size_t others_begin(std::size_t a) const { return other_offset_[a]; }
  std::size_t others_end(std::size_t a) const { return other_offset_[a + 1]; }

 private:
  std::vector<std::size_t> bond_offset_, other_offset_;  ///< per real particle, CSR
  std::vector<Bond<dim>> bonds_;
  std::vector<std::uint32_t> other_neighbour_;
  std::vector<float> other_gradient_factor_;
  std::vector<Tensor3> correction_inverse_;
  std::vector<std::uint8_t> detached_;
};

/// F and L of bonded particle a (`in`: the full neighbour lists).
template <int dim>
BondRates bond_rates(const PairInputs<dim>& in, const Particles<dim>& p,
                     const BondNetwork<dim>& bonds, std::size_t a);

/// The specific work [J/kg per s of `in.velocity`] the bond forces (not the hourglass
/// control) do on bonded particle a when the particles move at `in.velocity`: its share P K^-T :
/// sum_b V0_b (v_b - v_a) (x) g_ab / rho0 of their power, the one bond_accelerations' forces
/// deliver (docs/sph.md, "The compatible energy equation").
template <int dim>
double bond_work(const PairInputs<dim>& in, const Particles<dim>& p, const BondNetwork<dim>& bonds,
                 std::size_t a);

/// The bonds' accelerations of bonded particle a; `hourglass_coefficient` is alpha.
template <int dim>
BondAccelerations<dim> bond_accelerations(const PairInputs<dim>& in, const Particles<dim>& p,
                                          const BondNetwork<dim>& bonds, std::size_t a,
                                          double hourglass_coefficient);

/// The search radius that keeps a particle's bonds among its neighbours: half its longest bond,
/// with a margin for one step's stretch [m].
double bond_search_radius(double longest_bond);

/// The smallest singular value of a 3x3 tensor (padded to 3x3 with the identity in 1D / 2D): the
/// smallest stretch of a deformation gradient [-].
double smallest_stretch(const Tensor3& deformation_gradient);

/// The bulk viscosity q [Pa] of a particle compressing at tr L < 0 (0 otherwise): density
/// [kg/m^3], length l [m], sound speed [m/s], Q1 (linear), Q2 (quadratic).
double bulk_viscosity(double density, double length, double sound_speed, double divergence,
                      double linear, double quadratic);

/// P K^-T of an intact bonded particle from its Cauchy stress, F and K^-1 [Pa].
Tensor3 bond_stress_of(const Tensor3& cauchy_stress, const Tensor3& deformation_gradient,
                       const Tensor3& correction_inverse);

}  // namespace ringfrag::sph
