// Calibration of hardening constants to stress-strain curves (Section 2.6, Figure 3).
//
// The study fits the dynamic constants by least-squares regression on a hierarchical grid: the
// objective is evaluated on a regular grid over the parameter box, the best grid point is taken,
// and a finer grid is laid around it, until the grid spacing is negligible against the box.
//
//   hierarchical_grid_fit  the generic optimiser (any objective of n parameters);
//   read_stress_strain_csv test data, one row per (strain, rate, temperature, stress) point;
//   rms_error              the least-squares objective: each curve of the data (one strain rate,
//                          one temperature) is driven through a material point along uniaxial
//                          stress with the trial constants, and the model stress is compared with
//                          the data at the data strains.
//   synthetic_stress_strain  data from known constants plus Gaussian noise, to check that the
//                          calibration recovers them.
//
// Refinement rule (Figure 3): the child box is centred on the best point so far with a half-width
// of one parent grid spacing, clamped into the original bounds, so it shrinks by 2 / (points - 1)
// per level. Departure from the plain rule: if the best point lies on a face of the parent box
// that is not an original bound, the minimum may lie outside the parent box; the child then keeps
// the parent's size (the box moves instead of shrinking). Without this, the boxes can travel only
// a finite distance (the spacings form a geometric series) and a curved valley such as
// Rosenbrock's ends the search at a point that is not the minimum.
// Limitation: a grid is axis-aligned; in a narrow curved valley (Rosenbrock with 100 (y - x^2)^2)
// the box creeps along the valley and may stop at max_levels unconverged (reported, not hidden).
// Several minima: the best node of the coarse grid decides which one is found.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "shared_materials/parameters.hpp"

namespace ringfrag {

// ---------------------------------------------------------------------------------------------
// Generic optimiser

/// One fitted parameter and its search interval (the original box).
struct FitParameter {
  std::string name;
  double lower, upper;
};

struct GridFitSettings {
  /// Grid points per parameter and level, the box ends included. The child box is two parent
  /// spacings wide, so it shrinks by 2 / (points - 1) per level: at least 4 points are needed.
  int points_per_dimension = 5;
  int max_levels = 40;
  /// Converged when every parameter's grid spacing relative to its (upper - lower) range falls
  /// below this.
  double relative_tolerance = 1e-6;
};

struct GridFitResult {
  std::vector<double> values;  ///< best point found, in the order of the FitParameters
  double objective;            ///< objective at `values`
  int levels;                  ///< grid levels evaluated
  long evaluations;            ///< objective evaluations
  bool converged;              ///< relative_tolerance reached within max_levels
};

using GridFitObjective = std::function<double(const std::vector<double>&)>;
/// Called after every level with the level (1-based), the best point so far and its objective.
using GridFitProgress =
    std::function<void(int level, const std::vector<double>& best, double objective)>;

/// Minimises `objective` over the box of `parameters` on a hierarchy of regular grids (refinement
/// rule above). Throws InputError (naming the parameter) on an empty list, a
/// non-finite bound, lower >= upper, or fewer than 4 points per dimension. Non-finite objective
/// values count as worse than any finite one.
GridFitResult hierarchical_grid_fit(const GridFitObjective& objective,
                                    const std::vector<FitParameter>& parameters,
                                    const GridFitSettings& settings,
                                    const GridFitProgress& progress = {});

// ---------------------------------------------------------------------------------------------
// Test data

/// One point of a measured (or synthetic) stress-strain curve.
struct StressStrainPoint {
  double strain;       ///< axial true strain [-], >= 0 (loading direction positive)
  double strain_rate;  ///< axial true strain rate of the test [1/s], > 0
  double temperature;  ///< initial temperature of the test [K], > 0
  double stress;       ///< axial true stress [Pa], loading direction positive
};

/// Column names of the CSV files read and written here, in this order.
extern const char* const stress_strain_csv_header;  // "strain,strain_rate_per_s,..."

/// Reads a CSV file whose first non-comment line is stress_strain_csv_header; lines starting
/// with '#' and blank lines are skipped. Throws InputError naming file and line on a bad row.
std::vector<StressStrainPoint> read_stress_strain_csv(const std::string& file);
/// Writes the header, `comment` as '#' lines (if not empty) and one row per point.
void write_stress_strain_csv(const std::string& file, const std::vector<StressStrainPoint>& data,
                             const std::string& comment);

/// One test: the points of the data that share a strain rate and a temperature, sorted by strain.
struct TestCurve {
  double strain_rate;
  double temperature;
  std::vector<double> strains;
  std::vector<double> stresses;
};
/// Groups the data by (strain rate, temperature), curves sorted by rate, then temperature.
std::vector<TestCurve> group_curves(const std::vector<StressStrainPoint>& data);

// ---------------------------------------------------------------------------------------------
// Model curves and the objective

struct CurveModelSettings {
  int steps = 400;                 ///< time steps of the material-point path per curve
  double quasi_static_rate = 1.0;  ///< [1/s]; curves below it are run isothermal, others adiabatic
};

/// Copy of `base` with `values` set as overrides under "<material>/hardening/<name>".
Parameters with_trial_values(const Parameters& base, const std::string& material,
                             const std::vector<std::string>& names,
                             const std::vector<double>& values);

/// Axial stress [Pa] of the material "<material>" of `parameters`, driven along uniaxial stress at
/// `strain_rate` from `temperature` up to the largest of `strains`, linearly interpolated at
/// `strains`. "<material>/heating" is set to isothermal below quasi_static_rate, to adiabatic
/// otherwise. Beyond the end of a path that stopped at failure the stress of the last (failed)
/// sample is used.
std::vector<double> model_stresses(const Parameters& parameters, const std::string& material,
                                   double strain_rate, double temperature,
                                   const std::vector<double>& strains,
                                   const CurveModelSettings& settings = {});

/// Root-mean-square difference [Pa] between model and data stresses over all points of `data`,
/// with the trial `values` of the hardening constants `names` (see with_trial_values).
double rms_error(const Parameters& base, const std::string& material,
                 const std::vector<std::string>& names, const std::vector<double>& values,
                 const std::vector<StressStrainPoint>& data,
                 const CurveModelSettings& settings = {});

/// Parses "A=700e6:1000e6,B=500e6:1000e6,n=0.1:0.5" against the declared constants of a
/// hardening law. Throws InputError on an unknown name (listing the allowed ones), a repeated
/// name, a malformed range, or a range outside the constant's allowed [min, max].
std::vector<FitParameter> parse_fit_ranges(const std::string& text,
                                           const std::vector<ParameterSpec>& specs);

// ---------------------------------------------------------------------------------------------
// Synthetic data

struct SyntheticDataSettings {
  std::vector<double> strain_rates = {500, 1500, 2500};  ///< [1/s]
  std::vector<double> temperatures = {300, 700};         ///< [K]
  double max_strain = 0.2;                               ///< largest strain of every curve [-]
  int points_per_curve = 10;  ///< at strains max_strain * i / points_per_curve, i = 1..points
  double noise_pa = 5e6;      ///< standard deviation of the Gaussian noise on the stress [Pa]
  std::uint64_t seed = 1;     ///< of the std::mt19937_64 generating the noise
};

/// Model curves of `parameters` (see model_stresses) for every rate and temperature, plus noise.
std::vector<StressStrainPoint> synthetic_stress_strain(const Parameters& parameters,
                                                       const std::string& material,
                                                       const SyntheticDataSettings& synthetic,
                                                       const CurveModelSettings& settings = {});

}  // namespace ringfrag
