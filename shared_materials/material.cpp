#include "shared_materials/material.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ringfrag {
namespace {

/// Rotates the deviatoric stress of the last step with the spin (objective update).
Tensor3 rotate(const Tensor3& s, const Tensor3& spin, double dt, ObjectiveRate rate) {
  if (rate == ObjectiveRate::jaumann) return s + dt * (spin * s - s * spin);
  const Tensor3 half = 0.5 * dt * spin;
  const Tensor3 rotation = (Tensor3::Identity() - half).inverse() * (Tensor3::Identity() + half);
  return rotation * s * rotation.transpose();
}

void check_kinematics(const DeformationStep& step) {
  if (!(step.density > 0) || !std::isfinite(step.specific_internal_energy) || !(step.dt > 0)) {
    std::ostringstream m;
    m << "material update: invalid state (density " << step.density << " kg/m^3, specific energy "
      << step.specific_internal_energy << " J/kg, dt " << step.dt << " s)";
    throw std::runtime_error(m.str());
  }
}

}  // namespace

Material::Material(std::string name, std::unique_ptr<EquationOfState> eos,
                   std::unique_ptr<HardeningLaw> hardening, std::unique_ptr<DamageModel> damage,
                   StrengthOptions strength, InitialDamageField initial_damage,
                   std::unique_ptr<ProgrammedBurn> burn, double initial_temperature,
                   StrengthImperfection imperfection)
    : name_(std::move(name)),
      eos_(std::move(eos)),
      hardening_(std::move(hardening)),
      damage_(std::move(damage)),
      strength_(strength),
      initial_damage_(initial_damage),
      burn_(std::move(burn)),
      initial_temperature_(initial_temperature),
      imperfection_(std::move(imperfection)) {}

double Material::initial_specific_internal_energy() const {
  return eos_->initial_specific_internal_energy();
}

MaterialState Material::initial_state(std::uint64_t global_id,
                                      const Vector3& initial_position) const {
  MaterialState state;
  state.temperature = initial_temperature_;
  if (hardening_) state.strength_factor = imperfection_.factor(initial_position);
  if (damage_) {
    // Eq. 31 on the scale of the model's critical damage: D0 = D0_max rand^2 D_c, so that
    // D0_max means the same for JCf and DRf (D_c = 1) and LEf (D_c < 1). See docs/materials.md.
    state.damage = initial_damage_(global_id) * damage_->critical_damage();
    state.failed = state.damage >= damage_->critical_damage();
    state.damage_variables = damage_->initial_variables();
  }
  return state;
}

StressUpdate Material::update_fluid(const DeformationStep& step, MaterialState& state) const {
  const EosState eos = eos_->evaluate(step.density, step.specific_internal_energy);
  double fraction = 1.0;
  if (burn_) {
    const double v = eos_->reference_density() / step.density;
    state.burn_fraction =
        std::max(state.burn_fraction, burn_->burn_fraction(step.time, state.lighting_time, v));
    fraction = state.burn_fraction;
  }
  StressUpdate out;
  // A fluid carries no tension (pressure cutoff 0, LS-DYNA's default for explosive products):
  // with SPH's energy errors an expanded product particle could reach p < 0, pull its neighbours
  // and collapse onto them.
  out.pressure = std::max(0.0, fraction * eos.pressure);
  out.cauchy_stress = -out.pressure * Tensor3::Identity();
  out.sound_speed = eos.sound_speed;
  return out;
}

StressUpdate Material::update(const DeformationStep& step, MaterialState& state) const {
  check_kinematics(step);
  if (!hardening_) return update_fluid(step, state);
  const double dt = step.dt;

  // 1.-2. Objective rotation and elastic predictor with the damaged shear modulus (Eq. 27-28).
  const double softening = damage_ ? damage_->softening_factor(state.damage) : 1.0;
  const double shear_modulus = state.failed
                                   ? 0.0
                                   : softening * strength_.shear_modulus *
                                         hardening_->elastic_modulus_factor(state.temperature);
  const Tensor3 deviatoric_rate = deviator(step.rate_of_deformation);
  Tensor3 s = rotate(state.deviatoric_stress, step.spin, dt, strength_.objective_rate) +
              (2.0 * shear_modulus * dt) * deviatoric_rate;
  const double trial_stress = von_mises(s);

  // 3. Radial return to the damaged yield stress C_D sigma_y (Eq. 25-26).
  double plastic_increment = 0;
  StressUpdate out;
  const auto yield = [&](double dp, double rate) {
    return softening * state.strength_factor *
           hardening_->yield_stress(state.plastic_strain + dp, rate, state.temperature);
  };
  // The elastic domain of the step: q <= sigma_y at the start-of-step plastic strain and the
  // step's equivalent strain rate (so unloading from a fast plastic state is elastic).
  const double strain_rate = std::sqrt(2.0 / 3.0 * contract(deviatoric_rate, deviatoric_rate));
  if (state.failed) {
    s.setZero();
  } else if (trial_stress > yield(0.0, strain_rate)) {
    const ReturnResult r = radial_return(trial_stress, shear_modulus, dt, strain_rate,
                                         strength_.return_mapping, yield);
    plastic_increment = r.plastic_strain_increment;
    s *= r.equivalent_stress / trial_stress;
    out.return_mapping_iterations = r.iterations;
  }
  const double equivalent_stress = von_mises(s);

  // 4. Plastic work and Taylor-Quinney heating (Eq. 5).
  state.plastic_strain += plastic_increment;
  state.plastic_strain_rate = plastic_increment / dt;
  state.plastic_work += equivalent_stress * plastic_increment;
  if (strength_.adiabatic) {
    state.temperature += strength_.taylor_quinney * equivalent_stress * plastic_increment /
                         (step.density * strength_.specific_heat);
  }

  // 5. Pressure from the EOS; failed material carries no tension (errata 9).
  const EosState eos = eos_->evaluate(step.density, step.specific_internal_energy);
  double pressure = state.failed ? std::max(eos.pressure, 0.0) : eos.pressure;

  // 6. Damage accumulation (Eq. 16) at the triaxiality eta = sigma_m / sigma_eq (Eq. 17).
  out.triaxiality = equivalent_stress > 0 ? -pressure / equivalent_stress : 0.0;
  out.equivalent_stress = equivalent_stress;
  if (damage_ && !state.failed) {
    DamageInput in;
    in.plastic_strain_increment = plastic_increment;
    in.plastic_strain = state.plastic_strain;
    in.plastic_strain_rate = state.plastic_strain_rate;
    in.equivalent_stress = equivalent_stress;
    in.triaxiality = out.triaxiality;
    in.temperature = state.temperature;
    in.plastic_work = state.plastic_work;
    damage_->accumulate(in, state);
    // 7. Failure (Eq. 15): the point keeps only its compressive pressure.
    if (state.failed) {
      s.setZero();
      pressure = std::max(pressure, 0.0);
    }
  }

  state.deviatoric_stress = s;
  out.pressure = pressure;
  out.cauchy_stress = s - pressure * Tensor3::Identity();
  const double current_shear = state.failed ? 0.0 : shear_modulus;
  out.sound_speed =
      std::sqrt(eos.sound_speed * eos.sound_speed + 4.0 * current_shear / (3.0 * step.density));
  return out;
}

std::string Material::describe() const {
  std::ostringstream d;
  d << name_ << ": eos " << eos_->name();
  if (hardening_) {
    d << ", hardening " << hardening_->name() << ", damage "
      << (damage_ ? damage_->name() : std::string("none")) << ", return mapping "
      << (strength_.return_mapping.method == ReturnMappingMethod::newton ? "Newton" : "one-step")
      << ", objective rate "
      << (strength_.objective_rate == ObjectiveRate::jaumann ? "Jaumann" : "Hughes-Winget")
      << (strength_.adiabatic ? ", adiabatic" : ", isothermal");
    if (damage_) {
      d << ", triaxiality cutoff " << (damage_->switches().triaxiality_cutoff ? "on" : "off")
        << ", threshold strain "
        << (damage_->switches().threshold ? std::to_string(damage_->switches().threshold_strain)
                                          : std::string("off"))
        << ", D0_max " << initial_damage_.max_damage << " (seed " << initial_damage_.seed << ")";
    }
    if (imperfection_.active()) {
      d << ", yield-stress field " << imperfection_.relative_deviation() << " over "
        << imperfection_.correlation_length() << " m";
    }
  }
  if (burn_) d << ", programmed burn at " << burn_->detonation_velocity() << " m/s";
  return d.str();
}

}  // namespace ringfrag
