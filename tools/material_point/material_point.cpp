#include "tools/material_point/material_point.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "run_support/atomic_file.hpp"

namespace ringfrag {
namespace {

/// State of the driven point between steps: the material history plus density and energy.
struct PointState {
  MaterialState material;
  double density;
  double specific_internal_energy;
  Tensor3 stress = Tensor3::Zero();
};

struct StepResult {
  PointState next;
  StressUpdate update;
};

/// One step with the lateral rate of deformation `lateral_rate` (on y and z).
StepResult take_step(const Material& material, const PointState& start, double axial_rate,
                     double lateral_rate, double dt, double time) {
  DeformationStep step;
  step.rate_of_deformation = Vector3(axial_rate, lateral_rate, lateral_rate).asDiagonal();
  step.dt = dt;
  step.time = time;
  step.density = start.density * std::exp(-step.rate_of_deformation.trace() * dt);
  const double mean_density = 0.5 * (start.density + step.density);
  // Stress power of the start-of-step stress (explicit, as in the solvers' energy equation).
  step.specific_internal_energy =
      start.specific_internal_energy +
      dt * contract(start.stress, step.rate_of_deformation) / mean_density;
  StepResult r{start, {}};
  r.update = material.update(step, r.next.material);
  r.next.density = step.density;
  r.next.specific_internal_energy = step.specific_internal_energy;
  r.next.stress = r.update.cauchy_stress;
  return r;
}

/// Uniaxial stress: secant iterations on the lateral rate until sigma_yy = sigma_zz = 0.
/// The lateral stress is only piecewise smooth in the lateral rate (the Newton return stops at a
/// relative 1e-5), so the secant may stall at that level: then the best iterate is taken if its
/// lateral stress is below 1e-4 of the axial one.
StepResult take_uniaxial_stress_step(const Material& material, const PointState& start,
                                     double axial_rate, double& lateral_rate, double dt,
                                     double time) {
  double d0 = lateral_rate;
  StepResult r0 = take_step(material, start, axial_rate, d0, dt, time);
  double f0 = r0.update.cauchy_stress(1, 1);
  double d1 = d0 + 1e-3 * std::fabs(axial_rate) + 1e-12;
  StepResult best = r0;
  double best_residual = std::fabs(f0), best_rate = d0, scale = 1e6;
  for (int iteration = 0; iteration < 40; ++iteration) {
    StepResult r1 = take_step(material, start, axial_rate, d1, dt, time);
    const double f1 = r1.update.cauchy_stress(1, 1);
    scale = std::fmax(std::fabs(r1.update.cauchy_stress(0, 0)), 1e6);
    if (std::fabs(f1) < best_residual) {
      best = r1;
      best_residual = std::fabs(f1);
      best_rate = d1;
    }
    if (best_residual <= 1e-9 * scale || r1.next.material.failed || f1 == f0) break;
    const double d2 = d1 - f1 * (d1 - d0) / (f1 - f0);
    d0 = d1;
    f0 = f1;
    d1 = d2;
  }
  if (best_residual > 1e-4 * scale && !best.next.material.failed) {
    throw std::runtime_error("uniaxial stress: lateral stress did not converge to zero");
  }
  lateral_rate = best_rate;
  return best;
}

PathSample sample(const PointState& p, const StressUpdate& u, double time, double strain) {
  return {time,
          strain,
          p.stress(0, 0),
          von_mises(deviator(p.stress)),
          u.pressure,
          p.material.plastic_strain,
          p.material.plastic_strain_rate,
          p.material.temperature,
          p.material.damage,
          u.triaxiality,
          p.density,
          p.material.failed};
}

}  // namespace

LoadPath load_path_from_name(const std::string& name) {
  return select_by_name("path", name, {"uniaxial stress", "uniaxial strain"}) == 0
             ? LoadPath::uniaxial_stress
             : LoadPath::uniaxial_strain;
}

std::vector<PathSample> drive_material_point(const Material& material,
                                             const PathSettings& settings) {
  if (!(settings.strain_rate != 0) || !(settings.max_strain > 0) || settings.steps < 1) {
    throw InputError("material point: need strain rate != 0, max strain > 0 and steps >= 1");
  }
  PointState point{material.initial_state(settings.point_id, Vector3::Zero()),
                   material.reference_density(), material.initial_specific_internal_energy()};
  point.material.temperature = settings.initial_temperature;
  point.material.strength_factor = 1.0;  // the mean material: no place, no imperfection field
  const double dt = settings.max_strain / std::fabs(settings.strain_rate) / settings.steps;
  // Elastic Poisson contraction as the first guess of the lateral rate.
  double lateral_rate = -material.strength().poisson_ratio * settings.strain_rate;

  std::vector<PathSample> samples = {sample(point, StressUpdate{}, 0.0, 0.0)};
  for (int n = 1; n <= settings.steps; ++n) {
    const double time = n * dt;
    StepResult r = settings.path == LoadPath::uniaxial_stress
                       ? take_uniaxial_stress_step(material, point, settings.strain_rate,
                                                   lateral_rate, dt, time)
                       : take_step(material, point, settings.strain_rate, 0.0, dt, time);
    point = r.next;
    samples.push_back(sample(point, r.update, time, settings.strain_rate * time));
    if (settings.stop_at_failure && point.material.failed) break;
  }
  return samples;
}

void write_path_csv(const std::string& file, const std::vector<PathSample>& samples,
                    const std::string& comment) {
  AtomicFile csv(file);  // complete or absent; OutputError on a failed write
  std::ofstream& out = csv.stream();
  out << "# " << comment << "\n"
      << "time_s,strain,stress_pa,equivalent_stress_pa,pressure_pa,plastic_strain,"
         "plastic_strain_rate_per_s,temperature_k,damage,triaxiality,density_kgpm3,failed\n";
  for (const auto& s : samples) {
    out << s.time << ',' << s.strain << ',' << s.stress << ',' << s.equivalent_stress << ','
        << s.pressure << ',' << s.plastic_strain << ',' << s.plastic_strain_rate << ','
        << s.temperature << ',' << s.damage << ',' << s.triaxiality << ',' << s.density << ','
        << (s.failed ? 1 : 0) << '\n';
  }
  csv.commit();
}

}  // namespace ringfrag
