#include "shared_materials/bore_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "shared_materials/bore_pressure_table.hpp"
#include "shared_materials/ring_load_table.hpp"

namespace ringfrag {

BorePressure::BorePressure(JwlParameters products, double initial_radius,
                           double detonation_velocity, double initiation_z)
    : products_(std::move(products)),
      initial_radius_(initial_radius),
      detonation_velocity_(detonation_velocity),
      initiation_z_(initiation_z) {
  if (!(initial_radius_ > 0) || !(detonation_velocity_ > 0)) {
    std::ostringstream m;
    m << "bore pressure: need initial radius > 0 and detonation velocity > 0 (got "
      << initial_radius_ << " m, " << detonation_velocity_ << " m/s)";
    throw InputError(m.str());
  }
}

BorePressure BorePressure::from_parameters(const Scope& scope, double default_radius,
                                           double default_initiation_z) {
  const double radius = scope.get({"initial radius", default_radius, 1e-6, 10, "m",
                                   "bore radius at t = 0 (the ring's inner radius)"});
  const double velocity =
      scope.get({"detonation velocity", 8250, 1, 1e5, "m/s", "study Section 2.7"});
  const double z0 = scope.get({"initiation z", default_initiation_z, -100, 100, "m",
                               "axial position of the initiation point"});
  return BorePressure(read_jwl_parameters(scope.sub("JWL")), radius, velocity, z0);
}

double BorePressure::lighting_time(double z) const {
  return std::fabs(z - initiation_z_) / detonation_velocity_;
}

double BorePressure::pressure(double time, double z, double current_radius) const {
  if (time < lighting_time(z)) return 0.0;
  const double ratio = std::max(current_radius, 1e-12) / initial_radius_;
  return std::max(0.0, jwl_isentrope_pressure(products_, std::max(ratio * ratio, 1.0)));
}

namespace {

/// No pressure on the bore: the recorded load acts on the ring's material instead.
class NoBorePressure : public BoreLoading {
 public:
  double pressure(double, double, double) const override { return 0.0; }
};

/// The file named by `scope/entry`, which `scope/setting = value` needs: absolute, or relative to
/// the case file's folder, so that a case and its tables move together. A missing entry is an
/// InputError naming both entries and what the file holds (`holds`).
std::string table_path(const Scope& scope, const std::string& entry, const std::string& setting,
                       const std::string& value, const std::string& holds) {
  if (!scope.has(entry)) {
    throw InputError("'" + scope.path(entry) + "' is needed with '" + scope.path(setting) + " = " +
                     value + "' (" + holds + ")");
  }
  namespace fs = std::filesystem;
  fs::path file = scope.get_string(entry, "");
  const std::string& origin = scope.parameters().origin();
  if (file.is_relative() && fs::exists(fs::path(origin))) {
    file = fs::path(origin).parent_path() / file;
  }
  return file.string();
}

}  // namespace

std::unique_ptr<BoreLoading> make_bore_pressure(const Scope& scope, double default_radius,
                                                double default_initiation_z) {
  const int loading = select_by_name(scope.path("loading"), scope.get_string("loading", "analytic"),
                                     {"analytic", "table", "recorded load"});
  if (loading == 0) {
    return std::make_unique<BorePressure>(
        BorePressure::from_parameters(scope, default_radius, default_initiation_z));
  }
  if (loading == 2) return std::make_unique<NoBorePressure>();  // make_recorded_load's field
  return std::make_unique<TabulatedBorePressure>(TabulatedBorePressure::from_file(
      table_path(scope, "table file", "loading", "table",
                 "a CSV 'time_s,z_m,pressure_pa', such as the bore_pressure.csv of an SPH "
                 "'ring' run")));
}

std::shared_ptr<const RecordedRingLoad> make_recorded_load(const Scope& scope) {
  if (scope.get_string("loading", "analytic") != "recorded load") return nullptr;
  return std::make_shared<RecordedRingLoad>(RecordedRingLoad::from_file(
      table_path(scope, "load file", "loading", "recorded load",
                 "a CSV 'time_s,r0_m,z0_m,radial_m_s2,axial_m_s2', such as the ring_load.csv of "
                 "an SPH 'ring' run")));
}

EndLoading make_end_pressure(const Scope& scope) {
  const std::string loading = scope.get_string("end loading", "none");
  if (select_by_name(scope.path("end loading"), loading, {"none", "table"}) == 0) return {};
  EndLoading end;
  for (const char* name : {"end table lower", "end table upper"}) {
    auto table = std::make_shared<TabulatedBorePressure>(TabulatedBorePressure::from_file(
        table_path(scope, name, "end loading", "table",
                   "a CSV 'time_s,r_m,pressure_pa', such as the end_pressure_lower.csv / "
                   "end_pressure_upper.csv of an SPH 'ring' run"),
        "r_m"));
    (name == std::string("end table lower") ? end.lower : end.upper) = table;
  }
  return end;
}

}  // namespace ringfrag
