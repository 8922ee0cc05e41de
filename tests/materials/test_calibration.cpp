// Calibration (Section 2.6, Figure 3): the hierarchical grid optimiser, the stress-strain data
// files, and recovery of known hardening constants from noisy synthetic data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "tools/material_point/calibration.hpp"

namespace ringfrag {
namespace {

// --- hierarchical_grid_fit ----------------------------------------------------------------------

// Minimum at independent, irrational values (never a grid node), different scales per parameter
// and a mild coupling between the first two parameters.
TEST(GridFit, FindsMinimumOfShiftedQuadraticTo1e6) {
  const std::vector<double> minimum = {1.0 / M_PI, -std::sqrt(2.0), 100 * std::exp(1.0)};
  const auto objective = [&](const std::vector<double>& x) {
    const double u = x[0] - minimum[0], v = x[1] - minimum[1], w = (x[2] - minimum[2]) / 100;
    return 3 + 2 * u * u + v * v + 0.5 * u * v + 4 * w * w;
  };
  GridFitSettings settings;
  settings.relative_tolerance = 1e-8;
  const auto result =
      hierarchical_grid_fit(objective, {{"u", -2, 3}, {"v", -4, 1}, {"w", 0, 500}}, settings);
  ASSERT_TRUE(result.converged);
  EXPECT_NEAR(result.values[0], minimum[0], 1e-6);
  EXPECT_NEAR(result.values[1], minimum[1], 1e-6);
  EXPECT_NEAR(result.values[2], minimum[2], 1e-6 * 100);  // same relative accuracy: scale 100
  EXPECT_NEAR(result.objective, 3.0, 1e-10);
  EXPECT_EQ(result.evaluations, result.levels * 125L);  // 5^3 nodes per level
}

// A curved valley, (1 - x)^2 + 10 (y - x^2)^2, minimum 0 at (1, 1); box chosen so that (1, 1) is
// no grid node.
TEST(GridFit, FindsMinimumOfRosenbrockValleyTo1e3) {
  const auto rosenbrock = [](const std::vector<double>& p) {
    const double x = p[0], y = p[1];
    return (1 - x) * (1 - x) + 10 * (y - x * x) * (y - x * x);
  };
  GridFitSettings settings;  // 5 points per dimension
  settings.relative_tolerance = 1e-7;
  const auto result =
      hierarchical_grid_fit(rosenbrock, {{"x", -1.3, 2.1}, {"y", -0.7, 3.1}}, settings);
  ASSERT_TRUE(result.converged);
  EXPECT_NEAR(result.values[0], 1.0, 1e-3);
  EXPECT_NEAR(result.values[1], 1.0, 1e-3);
}

TEST(GridFit, StopsUnconvergedAfterMaxLevelsAndReportsProgress) {
  GridFitSettings settings;
  settings.max_levels = 3;
  std::vector<double> reported;
  const auto result = hierarchical_grid_fit(
      [](const std::vector<double>& x) { return std::abs(x[0] - 0.3); }, {{"x", 0, 1}}, settings,
      [&](int level, const std::vector<double>&, double objective) {
        EXPECT_EQ(level, static_cast<int>(reported.size()) + 1);
        reported.push_back(objective);
      });
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.levels, 3);
  EXPECT_EQ(result.evaluations, 15);
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_GE(reported[0], reported[1]);  // the best objective never increases
  EXPECT_GE(reported[1], reported[2]);
}

TEST(GridFit, MinimumOnTheBoundIsClampedIntoTheBox) {
  const auto result = hierarchical_grid_fit([](const std::vector<double>& x) { return x[0]; },
                                            {{"x", 2, 7}}, GridFitSettings{});
  EXPECT_TRUE(result.converged);
  EXPECT_DOUBLE_EQ(result.values[0], 2.0);
}

TEST(GridFit, NonFiniteObjectiveCountsAsWorst) {
  const auto result = hierarchical_grid_fit(
      [](const std::vector<double>& x) { return x[0] < 0.5 ? NAN : (x[0] - 0.75) * (x[0] - 0.75); },
      {{"x", 0, 1}}, GridFitSettings{});
  EXPECT_NEAR(result.values[0], 0.75, 1e-6);
}

// --- bad input
// ------------------------------------------------------------------------------------

void expect_input_error_naming(const std::function<void()>& call, const std::string& word) {
  try {
    call();
    ADD_FAILURE() << "no InputError (expected one naming '" << word << "')";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
  }
}

const GridFitObjective kFlat = [](const std::vector<double>&) { return 0.0; };

TEST(GridFit, RejectsBadInputNamingTheParameter) {
  const GridFitSettings settings;
  expect_input_error_naming(
      [&] {
        hierarchical_grid_fit(kFlat, {{"A", 1, 2}, {"B", 5, 5}}, settings);
      },
      "'B'");
  expect_input_error_naming(
      [&] {
        hierarchical_grid_fit(kFlat, {{"n", 0.5, 0.1}}, settings);
      },
      "'n'");
  expect_input_error_naming(
      [&] {
        hierarchical_grid_fit(kFlat, {{"C", 0, INFINITY}}, settings);
      },
      "'C'");
  expect_input_error_naming([&] { hierarchical_grid_fit(kFlat, {}, settings); }, "no parameters");
  GridFitSettings three_points;
  three_points.points_per_dimension = 3;
  expect_input_error_naming(
      [&] {
        hierarchical_grid_fit(kFlat, {{"A", 1, 2}}, three_points);
      },
      "points_per_dimension");
}

const std::vector<ParameterSpec> kSpecs = {{"A", 880e6, 0, 1e10, "Pa", "test"},
                                           {"n", 0.26, 0, 5, "-", "test"}};

TEST(Calibration, ParsesFitRangesAndRejectsUnknownNames) {
  const auto fit = parse_fit_ranges("A=700e6:1000e6, n=0.1:0.5", kSpecs);
  ASSERT_EQ(fit.size(), 2u);
  EXPECT_EQ(fit[0].name, "A");
  EXPECT_DOUBLE_EQ(fit[0].lower, 700e6);
  EXPECT_DOUBLE_EQ(fit[1].upper, 0.5);
  expect_input_error_naming([] { parse_fit_ranges("Q=1:2", kSpecs); }, "allowed: 'A', 'n'");
  expect_input_error_naming([] { parse_fit_ranges("A=1:2,A=3:4", kSpecs); }, "twice");
  expect_input_error_naming([] { parse_fit_ranges("n=0.1:9", kSpecs); }, "[0, 5]");
  expect_input_error_naming([] { parse_fit_ranges("n=0.1", kSpecs); }, "NAME=LOWER:UPPER");
}

// --- data files
// -----------------------------------------------------------------------------------

std::string write_temporary(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Calibration, ReadsStressStrainCsvWithComments) {
  const auto file = write_temporary("calibration_ok.csv",
                                    "# Lee and Yeh, digitised\n"
                                    "strain,strain_rate_per_s,temperature_k,stress_pa\n"
                                    "0.05, 500, 300, 1.2e9\n"
                                    "\n"
                                    "# second curve\n"
                                    "0.1,1500,700,9.5e8\n"
                                    "0.02,500,300,1.1e9\n");
  const auto data = read_stress_strain_csv(file);
  ASSERT_EQ(data.size(), 3u);
  EXPECT_DOUBLE_EQ(data[0].stress, 1.2e9);
  EXPECT_DOUBLE_EQ(data[1].temperature, 700);
  const auto curves = group_curves(data);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_DOUBLE_EQ(curves[0].strain_rate, 500);
  ASSERT_EQ(curves[0].strains.size(), 2u);
  EXPECT_DOUBLE_EQ(curves[0].strains[0], 0.02);  // sorted by strain
  EXPECT_DOUBLE_EQ(curves[0].stresses[0], 1.1e9);
}

TEST(Calibration, RejectsBadCsvRowNamingFileAndLine) {
  const std::string header = "strain,strain_rate_per_s,temperature_k,stress_pa\n";
  const auto bad_number =
      write_temporary("calibration_bad.csv", header + "0.1,500,300,1e9\n" + "0.2,500,hot,1e9\n");
  expect_input_error_naming([&] { read_stress_strain_csv(bad_number); }, bad_number + ":3");
  const auto short_row = write_temporary("calibration_short.csv", "#c\n" + header + "0.1,500\n");
  expect_input_error_naming([&] { read_stress_strain_csv(short_row); }, short_row + ":3");
  const auto no_header = write_temporary("calibration_header.csv", "0.1,500,300,1e9\n");
  expect_input_error_naming([&] { read_stress_strain_csv(no_header); }, no_header + ":1");
  const auto negative_rate = write_temporary("calibration_rate.csv", header + "0.1,-5,300,1e9\n");
  expect_input_error_naming([&] { read_stress_strain_csv(negative_rate); }, "strain rate");
  expect_input_error_naming([] { read_stress_strain_csv("/nonexistent/data.csv"); },
                            "/nonexistent/data.csv");
}

TEST(Calibration, WritesAndReadsBackStressStrainCsv) {
  const std::vector<StressStrainPoint> data = {{0.02, 500, 300, 1.234567891e9},
                                               {0.04, 500, 300, 1.3e9}};
  const std::string file = testing::TempDir() + "calibration_roundtrip.csv";
  write_stress_strain_csv(file, data, "synthetic\nseed 1");
  const auto back = read_stress_strain_csv(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[0].stress, data[0].stress, 1.0);
  EXPECT_DOUBLE_EQ(back[1].strain, 0.04);
}

// --- recovery of known constants
// ------------------------------------------------------------------

// Quasi-static curves are run isothermal, dynamic ones adiabatic: just below and above 1 1/s the
// rate term differs by C ln(1.1 / 0.9) = 0.5 %, but Taylor-Quinney heating of about 60 K at a
// strain of 0.2 softens the adiabatic curve by about 8 % (JC fit, m = 0.75).
TEST(Calibration, QuasiStaticCurvesAreIsothermal) {
  Parameters steel = Parameters::from_string(
      "subsection steel\n  set hardening = JC fit\n  set damage = none\nend\n");
  const std::vector<double> strains = {0.01, 0.2};
  const auto isothermal = model_stresses(steel, "steel", 0.9, 300, strains);
  const auto adiabatic = model_stresses(steel, "steel", 1.1, 300, strains);
  EXPECT_NEAR(adiabatic[0] / isothermal[0], 1.0, 0.01);
  EXPECT_LT(adiabatic[1], 0.95 * isothermal[1]);
  EXPECT_GT(adiabatic[1], 0.8 * isothermal[1]);
}

// "JC fit" law (Eq. 2) with known A, B, C that differ from the set's defaults, no damage (a
// failing point would cut the curves short). Synthetic curves as in the study's SHPB data: 3 rates
// x 2 temperatures x 10 points = 60 points, 5 MPa Gaussian noise.
TEST(Calibration, RecoversJohnsonCookConstantsFromNoisySyntheticData) {
  Parameters truth = Parameters::from_string(
      "subsection steel\n"
      "  set hardening = JC fit\n"
      "  set damage = none\n"
      "  subsection hardening\n"
      "    set A = 850e6\n"
      "    set B = 700e6\n"
      "    set C = 0.03\n"
      "  end\n"
      "end\n");
  SyntheticDataSettings synthetic;  // 500, 1500, 2500 1/s; 300, 700 K; 10 points up to 0.2
  synthetic.noise_pa = 5e6;
  synthetic.seed = 7;
  CurveModelSettings data_model;
  data_model.steps = 400;  // the data come from a finer path than the fit's model curves
  const auto data = synthetic_stress_strain(truth, "steel", synthetic, data_model);
  ASSERT_EQ(data.size(), 60u);

  CurveModelSettings fit_model;
  fit_model.steps = 100;
  GridFitSettings settings;
  settings.relative_tolerance = 1e-3;
  const std::vector<std::string> names = {"A", "B", "C"};
  const auto result = hierarchical_grid_fit(
      [&](const std::vector<double>& x) {
        return rms_error(truth, "steel", names, x, data, fit_model);
      },
      {{"A", 600e6, 1100e6}, {"B", 300e6, 1200e6}, {"C", 0.005, 0.08}}, settings);
  ASSERT_TRUE(result.converged);

  // Tolerances from the noise. Linearising the model about the truth, the least-squares estimate
  // has the covariance sigma^2 (J^T J)^-1, sigma = 5 MPa, J the sensitivities of the 60 stresses
  // (finite differences, 400-step paths). For these curves the standard deviations are 0.86 % of
  // A, 1.2 % of B and 4.2 % of C (A and C correlated, -0.86: a higher A with a lower C gives
  // similar curves). The bounds are 3.5 to 4 standard deviations; the bias of the coarser model
  // path (100 vs 400 steps, 0.6 MPa RMS at the truth) moves the noise-free fit by 0.1 % (A, B) and
  // 0.8 % (C). Over seeds 1-8 the errors stayed below 1.6 % (A), 2.6 % (B) and 9 % (C).
  EXPECT_NEAR(result.values[0], 850e6, 0.03 * 850e6);  // A within 3 %
  EXPECT_NEAR(result.values[1], 700e6, 0.05 * 700e6);  // B within 5 %
  EXPECT_NEAR(result.values[2], 0.03, 0.15 * 0.03);    // C within 15 %
  // The residual is the noise: RMS close to sqrt(57/60) 5 MPa = 4.9 MPa (60 points, 3 fitted).
  EXPECT_GT(result.objective, 3.5e6);
  EXPECT_LT(result.objective, 6.5e6);
}

}  // namespace
}  // namespace ringfrag
