// The vectorised neighbour sums of Eq. 1 (declared and explained in pair_sums.hpp).
//
// This file is compiled with -fassociative-math -fno-signed-zeros -fno-trapping-math
// -ffinite-math-only (sph/CMakeLists.txt), and nothing else is: GCC 12 keeps a floating-point
// sum in source order (a "fold-left" reduction, which it cannot vectorise when the loop also
// holds 32-bit neighbour indices) and will not vectorise a max of doubles with NaN semantics,
// even under `omp simd reduction`. With reassociation each SIMD lane sums its own neighbours
// and the lanes are added at the end: a fixed order for a given particle and neighbour list,
// so the results still do not depend on the thread count. Measured with a stand-alone harness
// (60 random neighbours per particle, one thread): rates 12.4 -> 8.3 ns per pair, forces 8.6 ->
// 7.0 ns per pair.
#include "sph/pair_sums.hpp"

#include <algorithm>

#include "sph/neighbour_search.hpp"  // squared_norm

namespace ringfrag::sph {

namespace pair_detail {

/// Which of the rates loop's sums a pass computes: all of them (the trapezoidal energy
/// equation's rates), the kinematic ones only (the velocity gradient, the divergence, the
/// correction moments, max mu: the rates of the compatible energy equation, whose energy comes
/// from the work pass), or the energy sums only with Pi_ab from in.viscosity_velocity (work_sums).
enum class Sums { all, kinematic, work };

/// mu_ab of Monaghan 1992, h_ab v_ab . x_ab / (r^2 + 0.01 h_ab^2) for an approaching pair, else
/// 0 (no branch: approach and recession alternate unpredictably between pairs).
inline double approach_rate(double v_dot_x, double r2, double h_ab) {
  return h_ab * std::min(v_dot_x, 0.0) * (1.0 / (r2 + 0.01 * h_ab * h_ab));
}

/// Pi_ab of Monaghan 1992 from mu_ab. 1 / rho_ab does not wait for mu: the two divisions run
/// side by side.
inline double viscosity(double mu, double alpha, double beta, double c_ab, double rho_ab) {
  const double inverse_rho_ab = 1.0 / rho_ab;
  return (-alpha * c_ab + beta * mu) * mu * inverse_rho_ab;
}

/// x_ab . L x_ab over the dim x dim block of a 3x3 column-major L.
template <int dim>
inline double quadratic_form(const double* L, const double* x_ab) {
  double q = 0;
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) q += x_ab[i] * L[i + 3 * j] * x_ab[j];
  return q;
}

/// Pi_ab of a pair of two particles whose material reconstructs its viscosity
/// (MaterialNumerics::viscosity_reconstruction). Each side's linear velocity field is carried to
/// the pair's midpoint, v_a - phi L_a x_ab / 2 and v_b + phi L_b x_ab / 2 (the linear
/// reconstruction of Frontiere, Raskin & Owen 2017, J. Comput. Phys. 332, 160), so the approach
/// rate reads only the relative motion the gradients do not explain:
///     w = v_ab . x_ab - phi (x_ab . L_a x_ab + x_ab . L_b x_ab) / 2,
/// zero for any affine motion (L_a = L_b, phi = 1), the wall's isochoric stretch included. phi is
/// van Leer's limiter of the two sides' slopes, 4 q_a q_b / (q_a + q_b)^2 where they agree in
/// sign, else 0: a shock, where the gradient jumps, keeps Monaghan's full viscosity. The linear
/// term acts on receding pairs too (-alpha c h w / (r^2 + 0.01 h^2), of either sign: the form of
/// a physical viscosity, Cleary & Monaghan 1999, J. Comput. Phys. 148, 227), so particle-scale
/// noise is damped without a mean repulsion; the quadratic term stays one-sided. Dissipative for
/// either sign of w (the linear term's dissipation alpha c h w^2 |dW/dr| / (r rho (r^2 + 0.01
/// h^2)) >= 0); symmetric in a and b, so momentum and energy are conserved as with Monaghan's.
/// `reconstruct` 0 gives Monaghan 1992's Pi_ab of v_dot_x.
template <int dim>
inline double reconstructed_viscosity(double v_dot_x, const double* x_ab, double r2, double h_ab,
                                      const double* L_a, const double* L_b, double reconstruct,
                                      double alpha, double beta, double c_ab, double rho_ab) {
  const double q_a = quadratic_form<dim>(L_a, x_ab), q_b = quadratic_form<dim>(L_b, x_ab);
  const double sum = q_a + q_b;
  const double limiter = 4.0 * std::max(q_a * q_b, 0.0) / (sum * sum + 1e-300);
  const double w = v_dot_x - reconstruct * 0.5 * limiter * sum;
  const double inverse = h_ab / (r2 + 0.01 * h_ab * h_ab);
  const double mu_approach = std::min(w, 0.0) * inverse;  // Monaghan's mu_ab of w
  const double mu_linear = mu_approach + reconstruct * (w * inverse - mu_approach);
  return (-alpha * c_ab * mu_linear + beta * mu_approach * mu_approach) / rho_ab;
}

/// Pi_ab of the pair (a, b): Monaghan 1992's, or (`reconstructed`: some material reconstructs
/// its viscosity) reconstructed_viscosity with the pair's factor reconstruction_a reconstruction_b.
template <int dim, bool reconstructed>
inline double pair_viscosity(const double* reconstruction, const double* gradient, std::size_t a,
                             std::size_t b, double v_dot_x, const double* x_ab, double r2,
                             double h_ab, double alpha, double beta, double c_ab, double rho_ab) {
  if constexpr (reconstructed) {
    return reconstructed_viscosity<dim>(v_dot_x, x_ab, r2, h_ab, gradient + 9 * a, gradient + 9 * b,
                                        reconstruction[a] * reconstruction[b], alpha, beta, c_ab,
                                        rho_ab);
  } else {
    return viscosity(approach_rate(v_dot_x, r2, h_ab), alpha, beta, c_ab, rho_ab);
  }
}

/// The particle a whose neighbours are summed: its values, read once before the loop.
template <int dim>
struct Centre {
  Centre(const PairInputs<dim>& in, std::size_t a)
      : h(in.smoothing_length[a]),
        c(in.sound_speed[a]),
        rho(in.density[a]),
        alpha(in.viscosity_linear[a]),
        beta(in.viscosity_quadratic[a]),
        mass(in.mass[a]) {
    for (int d = 0; d < dim; ++d) {
      x[d] = in.position[dim * a + d];
      v[d] = in.velocity[dim * a + d];
    }
  }
  double x[dim], v[dim];
  double h, c, rho, alpha, beta, mass;
};

}  // namespace pair_detail

namespace pair_detail {

/// A row-major dim x dim accumulator into a RateSums member.
template <int dim>
void store(const double* from, double (&to)[dim][dim]) {
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) to[i][j] = from[i * dim + j];
}

/// rate_sums with the pair form across an interface fixed at compile time (Eq. 1 costs no
/// division per pair), of the `sums` asked for.
template <int dim, bool solid, bool volume_form, bool contact, Sums sums, bool reconstructed>
RateSums<dim> rate_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                        std::size_t end) {
  RateSums<dim> s;
  const pair_detail::Centre<dim> centre(in, a);
  const int material = in.material[a];
  // Local copies of the pointers: stores to the reduction variables could otherwise alias the
  // struct's members and keep the loop scalar.
  const double *position = in.position, *velocity = in.velocity, *mass = in.mass,
               *density = in.density, *smoothing = in.smoothing_length,
               *sound_speed = in.sound_speed, *volume = in.volume, *alpha = in.viscosity_linear,
               *beta = in.viscosity_quadratic, *flag = in.artificial_stress_flag,
               *reconstruction = in.viscosity_reconstruction, *gradient = in.velocity_gradient;
  const float* gradient_factor = in.gradient_factor;
  const int* material_of = in.material;
  const std::uint32_t* neighbour = in.neighbour;
  constexpr bool work = sums == Sums::work, energy = sums != Sums::kinematic;
  const double* viscosity_velocity = work ? in.viscosity_velocity : velocity;
  double centre_viscosity_velocity[dim];
  for (int d = 0; d < dim; ++d) centre_viscosity_velocity[d] = viscosity_velocity[dim * a + d];
  double weighted[dim * dim] = {}, velocity_sum[dim * dim] = {}, moment[dim * dim] = {},
                        filled[dim * dim] = {}, own_weighted[dim * dim] = {};
  double divergence = 0, heating = 0, other_work = 0, laplacian = 0, weighted_trace = 0;
  double max_mu = 0, flagged = 0, other_material = 0;
#pragma omp simd reduction(+ : weighted[:dim * dim], velocity_sum[:dim * dim], moment[:dim * dim], \
                               filled[:dim * dim], own_weighted[:dim * dim], divergence, heating, \
                               other_work, flagged, other_material, laplacian, weighted_trace)    \
    reduction(max : max_mu)
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t b = neighbour[k];
    double x_ab[dim], dv[dim], grad[dim];
    double v_dot_x = 0, dv_grad = 0;
    for (int d = 0; d < dim; ++d) {
      x_ab[d] = centre.x[d] - position[dim * b + d];
      dv[d] = velocity[dim * b + d] - centre.v[d];
      grad[d] = gradient_factor[k] * x_ab[d];
      v_dot_x += (centre_viscosity_velocity[d] - viscosity_velocity[dim * b + d]) * x_ab[d];
      dv_grad += dv[d] * grad[d];
    }
    const double mb = mass[b], vb = work ? 0.0 : volume[b];  // (the work pass reads no V_b)
    if constexpr (energy) {
      double weight = mb;  // m_b rho_a / rho_b across an interface in the volume form
      if constexpr (volume_form) {
        weight *= material_of[b] == material ? 1.0 : centre.rho / density[b];
      }
      if constexpr (contact) {  // the other materials' pairs do work through the pressure only
        const double other = material_of[b] == material ? 0.0 : weight;
        other_work += other * dv_grad;
        weight -= other;
      }
      if constexpr (solid) {
        const double own_weight = material_of[b] == material ? weight : 0.0;
        for (int i = 0; i < dim; ++i)
          for (int j = 0; j < dim; ++j) {
            weighted[i * dim + j] += weight * dv[i] * grad[j];
            own_weighted[i * dim + j] += own_weight * dv[i] * grad[j];
          }
      } else {  // a fluid's stress is -p I: the trace is all its stress power reads
        weighted_trace += weight * dv_grad;
      }
    }
    if constexpr (!work) divergence += vb * dv_grad;
    if constexpr (solid && !work) {
      const double same = material_of[b] == material ? vb : 0.0;  // V_b or 0, no branch
      other_material += material_of[b] == material ? 0.0 : 1.0;
      laplacian += same * (centre.rho - density[b]) * gradient_factor[k];
      for (int i = 0; i < dim; ++i)
        for (int j = 0; j < dim; ++j) {
          velocity_sum[i * dim + j] += dv[i] * (same * grad[j]);
          moment[i * dim + j] -= x_ab[i] * (same * grad[j]);
          filled[i * dim + j] -= x_ab[i] * (vb * grad[j]);
        }
    }
    const double r2 = squared_norm<dim>(x_ab), h_ab = 0.5 * (centre.h + smoothing[b]);
    const double mu = pair_detail::approach_rate(v_dot_x, r2, h_ab);
    if constexpr (energy) {
      const double pi_ab = pair_viscosity<dim, reconstructed>(
          reconstruction, gradient, a, b, v_dot_x, x_ab, r2, h_ab, 0.5 * (centre.alpha + alpha[b]),
          0.5 * (centre.beta + beta[b]), 0.5 * (centre.c + sound_speed[b]),
          0.5 * (centre.rho + density[b]));
      heating -= 0.5 * mb * pi_ab * dv_grad;
    }
    if constexpr (!work) max_mu = std::max(max_mu, -mu);  // mu <= 0
    flagged += flag[b];
  }
  if constexpr (!solid) {  // isotropic with the trace, as uniform_fluid_rate_sums
    for (int i = 0; i < dim; ++i) weighted[i * dim + i] = weighted_trace / dim;
  }
  store<dim>(weighted, s.weighted), store<dim>(velocity_sum, s.velocity_sum);
  store<dim>(moment, s.moment), store<dim>(filled, s.filled_moment);
  store<dim>(own_weighted, s.own_weighted);
  s.divergence = divergence;
  s.density_laplacian = 2.0 * laplacian;
  s.viscous_heating = heating;
  s.other_work = other_work;
  s.max_mu = max_mu;
  s.artificial_stress_neighbours = flagged;
  s.other_material_neighbours = other_material;
  return s;
}

/// force_sums with the pair form across an interface fixed at compile time; `corrected`: the
/// pairs of a's own material read the corrected stress (the momentum correction), and
/// mass_gradient holds the own material's share, other_mass_gradient the others'.
template <int dim, bool volume_form, bool contact, bool corrected, bool reconstructed>
ForceSums<dim> force_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                          std::size_t end) {
  const pair_detail::Centre<dim> centre(in, a);
  const int material = in.material[a];
  const int* material_of = in.material;
  const double* contact_pressure = in.contact_pressure_over_rho2;
  const double *position = in.position, *velocity = in.velocity, *mass = in.mass,
               *density = in.density, *smoothing = in.smoothing_length,
               *sound_speed = in.sound_speed, *alpha = in.viscosity_linear,
               *beta = in.viscosity_quadratic, *stress_over_rho2 = in.stress_over_rho2;
  const float* gradient_factor = in.gradient_factor;
  const double* corrected_stress = in.corrected_stress_over_rho2;
  const double* flag = in.artificial_stress_flag;
  const double *reconstruction = in.viscosity_reconstruction, *gradient = in.velocity_gradient;
  const std::uint32_t* neighbour = in.neighbour;
  double mass_gradient[dim] = {}, acceleration[dim] = {}, other_gradient[dim] = {};
  double flagged = 0;
#pragma omp simd reduction(+ : mass_gradient[:dim], acceleration[:dim], other_gradient[:dim], \
                               flagged)
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t b = neighbour[k];
    double x_ab[dim], grad[dim];
    double v_dot_x = 0;
    const double weight = mass[b] * gradient_factor[k];
    for (int d = 0; d < dim; ++d) {
      x_ab[d] = centre.x[d] - position[dim * b + d];
      grad[d] = weight * x_ab[d];  // m_b grad_a W_ab
      v_dot_x += (centre.v[d] - velocity[dim * b + d]) * x_ab[d];
    }
    const double pi_ab = pair_viscosity<dim, reconstructed>(
        reconstruction, gradient, a, b, v_dot_x, x_ab, squared_norm<dim>(x_ab),
        0.5 * (centre.h + smoothing[b]), 0.5 * (centre.alpha + alpha[b]),
        0.5 * (centre.beta + beta[b]), 0.5 * (centre.c + sound_speed[b]),
        0.5 * (centre.rho + density[b]));
    const double* stress_b = stress_over_rho2 + 9 * static_cast<std::size_t>(b);
    // the volume form across an interface: m_b (S_a rho_a / rho_b + S_b rho_b / rho_a)
    double weight_a = 1.0, weight_b = 1.0;
    if constexpr (volume_form) {
      const double ratio = material_of[b] == material ? 1.0 : centre.rho / density[b];
      weight_a = ratio;
      weight_b = 1.0 / ratio;
    }
    // 1 within the material; 0 across an interface that exchanges only pressure
    const double own = material_of[b] == material ? 1.0 : 0.0;
    const double same = contact ? own : 1.0;
    const double contact_b = contact ? (1.0 - same) * contact_pressure[b] : 0.0;
    const double* corrected_b = stress_b;
    if constexpr (corrected) corrected_b = corrected_stress + 9 * static_cast<std::size_t>(b);
    for (int i = 0; i < dim; ++i) {
      double pair = -(pi_ab + weight_b * contact_b) * grad[i];
      for (int j = 0; j < dim; ++j) {
        double stress = stress_b[i + 3 * j];
        if constexpr (corrected) stress += own * (corrected_b[i + 3 * j] - stress);
        pair += same * weight_b * stress * grad[j];
      }
      acceleration[i] += pair;
      mass_gradient[i] += (corrected ? own : same) * weight_a * grad[i];
      if constexpr (contact || corrected) other_gradient[i] += (1.0 - own) * weight_a * grad[i];
    }
    flagged += flag[b];
  }
  ForceSums<dim> s;
  for (int d = 0; d < dim; ++d) {
    s.mass_gradient[d] = mass_gradient[d];
    s.acceleration[d] = acceleration[d];
    s.other_mass_gradient[d] = other_gradient[d];
  }
  s.artificial_stress_neighbours = flagged;
  return s;
}

}  // namespace pair_detail

namespace pair_detail {

/// rate_sums of the case's interface form.
template <int dim, bool solid, Sums sums, bool reconstructed>
RateSums<dim> rate_sums_of_form(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                std::size_t end) {
  constexpr bool r = reconstructed;
  if (in.interface_pressure_contact) {
    return in.interface_volume_form
               ? rate_sums<dim, solid, true, true, sums, r>(in, a, begin, end)
               : rate_sums<dim, solid, false, true, sums, r>(in, a, begin, end);
  }
  return in.interface_volume_form ? rate_sums<dim, solid, true, false, sums, r>(in, a, begin, end)
                                  : rate_sums<dim, solid, false, false, sums, r>(in, a, begin, end);
}

}  // namespace pair_detail

template <int dim, bool solid>
RateSums<dim> rate_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                        std::size_t end) {
  return pair_detail::rate_sums_of_form<dim, solid, pair_detail::Sums::all, false>(in, a, begin,
                                                                                   end);
}

template <int dim, bool solid>
RateSums<dim> kinematic_rate_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                  std::size_t end) {
  return pair_detail::rate_sums_of_form<dim, solid, pair_detail::Sums::kinematic, false>(
      in, a, begin, end);
}

template <int dim, bool solid>
RateSums<dim> work_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                        std::size_t end) {
  using pair_detail::Sums;
  if (in.viscosity_reconstruction != nullptr) {
    return pair_detail::rate_sums_of_form<dim, solid, Sums::work, true>(in, a, begin, end);
  }
  return pair_detail::rate_sums_of_form<dim, solid, Sums::work, false>(in, a, begin, end);
}

namespace pair_detail {

/// force_sums of the case's interface form and viscosity, corrected or not.
template <int dim, bool corrected, bool reconstructed>
ForceSums<dim> force_sums_of_viscosity(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                       std::size_t end) {
  constexpr bool c = corrected, r = reconstructed;
  if (in.interface_pressure_contact) {
    return in.interface_volume_form ? force_sums<dim, true, true, c, r>(in, a, begin, end)
                                    : force_sums<dim, false, true, c, r>(in, a, begin, end);
  }
  return in.interface_volume_form ? force_sums<dim, true, false, c, r>(in, a, begin, end)
                                  : force_sums<dim, false, false, c, r>(in, a, begin, end);
}

template <int dim, bool corrected>
ForceSums<dim> force_sums_of_form(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                  std::size_t end) {
  return in.viscosity_reconstruction != nullptr
             ? force_sums_of_viscosity<dim, corrected, true>(in, a, begin, end)
             : force_sums_of_viscosity<dim, corrected, false>(in, a, begin, end);
}

}  // namespace pair_detail

template <int dim>
ForceSums<dim> force_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                          std::size_t end) {
  return pair_detail::force_sums_of_form<dim, false>(in, a, begin, end);
}

template <int dim>
ForceSums<dim> corrected_force_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                    std::size_t end) {
  return pair_detail::force_sums_of_form<dim, true>(in, a, begin, end);
}

namespace pair_detail {

/// uniform_fluid_rate_sums of the `sums` asked for.
template <int dim, Sums sums>
RateSums<dim> uniform_fluid_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                 std::size_t end) {
  const pair_detail::Centre<dim> centre(in, a);
  const double *position = in.position, *velocity = in.velocity, *mass = in.mass,
               *density = in.density, *smoothing = in.smoothing_length,
               *sound_speed = in.sound_speed, *volume = in.volume;
  const float* gradient_factor = in.gradient_factor;
  const std::uint32_t* neighbour = in.neighbour;
  constexpr bool work = sums == Sums::work, energy = sums != Sums::kinematic;
  const double* viscosity_velocity = work ? in.viscosity_velocity : velocity;
  double centre_viscosity_velocity[dim];
  for (int d = 0; d < dim; ++d) centre_viscosity_velocity[d] = viscosity_velocity[dim * a + d];
  // A fluid's stress is -p I, so its stress power needs only the trace of `weighted`: one
  // sum instead of dim^2 (the accumulators no longer spill out of the registers).
  double power = 0, divergence = 0, heating = 0, max_mu = 0;
#pragma omp simd reduction(+ : power, divergence, heating) reduction(max : max_mu)
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t b = neighbour[k];
    double x_ab[dim], dv[dim], grad[dim];
    double v_dot_x = 0, dv_grad = 0;
    for (int d = 0; d < dim; ++d) {
      x_ab[d] = centre.x[d] - position[dim * b + d];
      dv[d] = velocity[dim * b + d] - centre.v[d];
      grad[d] = gradient_factor[k] * x_ab[d];
      v_dot_x += (centre_viscosity_velocity[d] - viscosity_velocity[dim * b + d]) * x_ab[d];
      dv_grad += dv[d] * grad[d];
    }
    if constexpr (!work) divergence += volume[b] * dv_grad;
    const double mu = pair_detail::approach_rate(v_dot_x, squared_norm<dim>(x_ab),
                                                 0.5 * (centre.h + smoothing[b]));
    if constexpr (energy) {
      const double mb = mass[b];
      power += mb * dv_grad;
      const double pi_ab =
          pair_detail::viscosity(mu, centre.alpha, centre.beta, 0.5 * (centre.c + sound_speed[b]),
                                 0.5 * (centre.rho + density[b]));
      heating -= 0.5 * mb * pi_ab * dv_grad;
    }
    if constexpr (!work) max_mu = std::max(max_mu, -mu);  // mu <= 0
  }
  RateSums<dim> s;  // weighted: isotropic with the trace m_b sum (v_b - v_a) . grad W
  for (int i = 0; i < dim; ++i) s.weighted[i][i] = power / dim;
  s.divergence = divergence;
  s.viscous_heating = heating;
  s.max_mu = max_mu;
  return s;
}

}  // namespace pair_detail

template <int dim>
RateSums<dim> uniform_fluid_rate_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                      std::size_t end) {
  return pair_detail::uniform_fluid_sums<dim, pair_detail::Sums::all>(in, a, begin, end);
}

template <int dim>
RateSums<dim> uniform_fluid_kinematic_rate_sums(const PairInputs<dim>& in, std::size_t a,
                                                std::size_t begin, std::size_t end) {
  return pair_detail::uniform_fluid_sums<dim, pair_detail::Sums::kinematic>(in, a, begin, end);
}

template <int dim>
RateSums<dim> uniform_fluid_work_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                      std::size_t end) {
  return pair_detail::uniform_fluid_sums<dim, pair_detail::Sums::work>(in, a, begin, end);
}

template <int dim>
ForceSums<dim> uniform_fluid_force_sums(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                        std::size_t end) {
  const pair_detail::Centre<dim> centre(in, a);
  const double *position = in.position, *velocity = in.velocity, *mass = in.mass,
               *density = in.density, *smoothing = in.smoothing_length,
               *sound_speed = in.sound_speed, *pressure_over_rho2 = in.pressure_over_rho2;
  const float* gradient_factor = in.gradient_factor;
  const std::uint32_t* neighbour = in.neighbour;
  double mass_gradient[dim] = {}, acceleration[dim] = {};
#pragma omp simd reduction(+ : mass_gradient[:dim], acceleration[:dim])
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t b = neighbour[k];
    double x_ab[dim];
    double v_dot_x = 0;
    for (int d = 0; d < dim; ++d) {
      x_ab[d] = centre.x[d] - position[dim * b + d];
      v_dot_x += (centre.v[d] - velocity[dim * b + d]) * x_ab[d];
    }
    const double mu = pair_detail::approach_rate(v_dot_x, squared_norm<dim>(x_ab),
                                                 0.5 * (centre.h + smoothing[b]));
    const double pi_ab =
        pair_detail::viscosity(mu, centre.alpha, centre.beta, 0.5 * (centre.c + sound_speed[b]),
                               0.5 * (centre.rho + density[b]));
    const double weight = mass[b] * gradient_factor[k];  // m_b grad_a W_ab = weight x_ab
    const double pair = weight * (-pressure_over_rho2[b] - pi_ab);
    for (int d = 0; d < dim; ++d) {
      acceleration[d] += pair * x_ab[d];
      mass_gradient[d] += weight * x_ab[d];
    }
  }
  ForceSums<dim> s;
  for (int d = 0; d < dim; ++d) {
    s.mass_gradient[d] = mass_gradient[d];
    s.acceleration[d] = acceleration[d];
  }
  return s;
}

namespace pair_detail {

/// f_ab^4 (R_a + R_b) grad W summed over the neighbours, or its power against (v_b - v_a) when
/// `heating` (then without the 1/2). One loop for both uses: they differ only in the last
/// product.
template <int dim, KernelType kernel, bool heating>
void artificial_stress_sum(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                           std::size_t end, double* result) {
  const pair_detail::Centre<dim> centre(in, a);
  double ra[9];
  for (int i = 0; i < 9; ++i) ra[i] = in.artificial_stress[9 * a + i];
  const double spacing = in.particle_spacing;
  const double *position = in.position, *velocity = in.velocity, *mass = in.mass,
               *smoothing = in.smoothing_length, *artificial_stress = in.artificial_stress;
  const float* gradient_factor = in.gradient_factor;
  const std::uint32_t* neighbour = in.neighbour;
  const int* material_of = in.material;
  const int material = in.material[a];
  const double across = in.artificial_stress_across_materials;
  double sum[dim] = {}, power = 0;
#pragma omp simd reduction(+ : sum[:dim], power)
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t b = neighbour[k];
    const double pair_weight = material_of[b] == material ? 1.0 : across;  // no branch
    double x_ab[dim];
    for (int d = 0; d < dim; ++d) x_ab[d] = centre.x[d] - position[dim * b + d];
    const double inverse_h = 1.0 / (0.5 * (centre.h + smoothing[b]));
    const double f = Kernel<dim>::template shape_without_branches<kernel>(
                         std::sqrt(squared_norm<dim>(x_ab)) * inverse_h) /
                     Kernel<dim>::template shape_without_branches<kernel>(spacing * inverse_h);
    const double f2 = f * f;
    const double weight =
        pair_weight * mass[b] * gradient_factor[k] * f2 * f2;  // m_b f^4 grad W / x_ab
    const double* rb = artificial_stress + 9 * static_cast<std::size_t>(b);
    for (int i = 0; i < dim; ++i) {
      double row = 0;
      for (int j = 0; j < dim; ++j) row += (ra[i + 3 * j] + rb[i + 3 * j]) * x_ab[j];
      if constexpr (heating) {
        power += (velocity[dim * b + i] - centre.v[i]) * weight * row;
      } else {
        sum[i] += weight * row;
      }
    }
  }
  if constexpr (heating) {
    result[0] = power;
  } else {
    for (int d = 0; d < dim; ++d) result[d] = sum[d];
  }
}

}  // namespace pair_detail

template <int dim>
double artificial_stress_heating(const PairInputs<dim>& in, std::size_t a, std::size_t begin,
                                 std::size_t end) {
  double power = 0;
  if (in.kernel == KernelType::cubic_spline) {
    pair_detail::artificial_stress_sum<dim, KernelType::cubic_spline, true>(in, a, begin, end,
                                                                            &power);
  } else {
    pair_detail::artificial_stress_sum<dim, KernelType::wendland_c2, true>(in, a, begin, end,
                                                                           &power);
  }
  return 0.5 * power;  // shared equally like the viscosity's
}

template <int dim>
ForceSums<dim> artificial_stress_acceleration(const PairInputs<dim>& in, std::size_t a,
                                              std::size_t begin, std::size_t end) {
  ForceSums<dim> s;
  if (in.kernel == KernelType::cubic_spline) {
    pair_detail::artificial_stress_sum<dim, KernelType::cubic_spline, false>(in, a, begin, end,
                                                                             s.acceleration);
  } else {
    pair_detail::artificial_stress_sum<dim, KernelType::wendland_c2, false>(in, a, begin, end,
                                                                            s.acceleration);
  }
  return s;
}

#define RINGFRAG_PAIR_SUMS(dim)                                                                    \
  template RateSums<dim> rate_sums<dim, true>(const PairInputs<dim>&, std::size_t, std::size_t,    \
                                              std::size_t);                                        \
  template RateSums<dim> rate_sums<dim, false>(const PairInputs<dim>&, std::size_t, std::size_t,   \
                                               std::size_t);                                       \
  template RateSums<dim> kinematic_rate_sums<dim, true>(const PairInputs<dim>&, std::size_t,       \
                                                        std::size_t, std::size_t);                 \
  template RateSums<dim> kinematic_rate_sums<dim, false>(const PairInputs<dim>&, std::size_t,      \
                                                         std::size_t, std::size_t);                \
  template RateSums<dim> uniform_fluid_kinematic_rate_sums<dim>(                                   \
      const PairInputs<dim>&, std::size_t, std::size_t, std::size_t);                              \
  template RateSums<dim> work_sums<dim, true>(const PairInputs<dim>&, std::size_t, std::size_t,    \
                                              std::size_t);                                        \
  template RateSums<dim> work_sums<dim, false>(const PairInputs<dim>&, std::size_t, std::size_t,   \
                                               std::size_t);                                       \
  template ForceSums<dim> force_sums<dim>(const PairInputs<dim>&, std::size_t, std::size_t,        \
                                          std::size_t);                                            \
  template ForceSums<dim> corrected_force_sums<dim>(const PairInputs<dim>&, std::size_t,           \
                                                    std::size_t, std::size_t);                     \
  template RateSums<dim> uniform_fluid_rate_sums<dim>(const PairInputs<dim>&, std::size_t,         \
                                                      std::size_t, std::size_t);                   \
  template RateSums<dim> uniform_fluid_work_sums<dim>(const PairInputs<dim>&, std::size_t,         \
                                                      std::size_t, std::size_t);                   \
  template ForceSums<dim> uniform_fluid_force_sums<dim>(const PairInputs<dim>&, std::size_t,       \
                                                        std::size_t, std::size_t);                 \
  template double artificial_stress_heating<dim>(const PairInputs<dim>&, std::size_t, std::size_t, \
                                                 std::size_t);                                     \
  template ForceSums<dim> artificial_stress_acceleration<dim>(const PairInputs<dim>&, std::size_t, \
                                                              std::size_t, std::size_t);
RINGFRAG_PAIR_SUMS(1)
RINGFRAG_PAIR_SUMS(2)
RINGFRAG_PAIR_SUMS(3)
#undef RINGFRAG_PAIR_SUMS

}  // namespace ringfrag::sph
