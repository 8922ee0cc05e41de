// The recorded ring load (shared_materials/ring_load_table.hpp): the specific force per cell of
// the ring's initial section, looked up at the nearest cell and linearly in time; refusal of
// malformed files; selection by `bore/loading = recorded load`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "shared_materials/bore_pressure.hpp"
#include "shared_materials/ring_load_table.hpp"
#include "test_support.hpp"

namespace ringfrag {
namespace {

// Cells at r0 = 20, 22 mm and z0 = 1, 3, 5 mm; g linear in time with distinct values per cell:
// radial = 1e6 (1 + c) t / 1 us, axial = -2e5 c t / 1 us (c = the cell's index in the file).
const double kTimes[] = {0.0, 1e-6, 3e-6};
const double kR[] = {0.020, 0.022};
const double kZ[] = {1e-3, 3e-3, 5e-3};

double radial(int c, double t) { return 1e6 * (1 + c) * t / 1e-6; }
double axial(int c, double t) { return -2e5 * c * t / 1e-6; }

std::string table_text() {
  std::ostringstream out;
  out.precision(17);
  out << "# a test table\ntime_s, r0_m, z0_m, radial_m_s2, axial_m_s2\n";
  for (double t : kTimes) {
    int c = 0;
    for (double r : kR) {
      for (double z : kZ) {
        out << t << ',' << r << ',' << z << ',' << radial(c, t) << ',' << axial(c, t) << '\n';
        ++c;
      }
    }
  }
  return out.str();
}

RecordedRingLoad load_of(const std::string& text) {
  std::istringstream in(text);
  return RecordedRingLoad::from_stream(in, "ring_load.csv");
}

TEST(RecordedRingLoad, NearestCellAndLinearInTime) {
  const RecordedRingLoad load = load_of(table_text());
  ASSERT_EQ(load.times().size(), 3u);
  // (20.9 mm, 3.9 mm) is nearest to cell (20, 3) = index 1; (21.1 mm, 4.1 mm) to (22, 5) = 5;
  // beyond the section the end cells: (30 mm, -1 mm) -> (22, 1) = 3.
  const struct {
    double r, z;
    int cell;
  } cases[] = {{0.0209, 3.9e-3, 1}, {0.0211, 4.1e-3, 5}, {0.030, -1e-3, 3}, {0.020, 1e-3, 0}};
  for (const auto& k : cases) {
    for (double t : {0.0, 0.5e-6, 1e-6, 2.2e-6, 3e-6}) {
      const RingLoadSample g = load.acceleration(t, k.r, k.z);
      EXPECT_NEAR(g.radial, radial(k.cell, t), 1e-6) << k.r << ' ' << k.z << ' ' << t;
      EXPECT_NEAR(g.axial, axial(k.cell, t), 1e-6) << k.r << ' ' << k.z << ' ' << t;
    }
  }
  // After the last time its values are held; before the first (here t = 0) nothing.
  EXPECT_NEAR(load.acceleration(5e-6, 0.020, 1e-3).radial, radial(0, 3e-6), 1e-6);
  EXPECT_EQ(load_of("time_s,r0_m,z0_m,radial_m_s2,axial_m_s2\n1e-6,0.02,0.001,5,6\n")
                .acceleration(0.5e-6, 0.02, 0.001)
                .radial,
            0.0);
}

TEST(RecordedRingLoad, MaterialSpanningCellsGetsTheirVolumeWeightedMean) {
  // The cells end midway: r at 21 mm, z at 2 and 4 mm. Material in [20.5, 21.5] x [2, 4] mm
  // (an element finer or offset from the recording's cells) lies in cells (20, 3) = 1 and
  // (22, 3) = 4 with the shares of int r dr: (21^2 - 20.5^2) / 2 = 10.375 and
  // (21.5^2 - 21^2) / 2 = 10.625 mm^2, i.e. 0.494 and 0.506.
  const RecordedRingLoad load = load_of(table_text());
  const auto shares = load.overlap(0.0205, 0.0215, 2e-3, 4e-3);
  ASSERT_EQ(shares.size(), 2u);
  const double w1 = 10.375 / 21.0, w4 = 10.625 / 21.0;
  EXPECT_EQ(shares[0].cell, 1u);
  EXPECT_EQ(shares[1].cell, 4u);
  EXPECT_NEAR(shares[0].weight, w1, 1e-12);
  EXPECT_NEAR(shares[1].weight, w4, 1e-12);
  const double t = 2e-6;
  const RingLoadSample g = load.acceleration(t, shares);
  EXPECT_NEAR(g.radial, w1 * radial(1, t) + w4 * radial(4, t), 1e-6);
  EXPECT_NEAR(g.axial, w1 * axial(1, t) + w4 * axial(4, t), 1e-6);
  // Beyond the section (an extruded layer, a finer mesh's last element) counts in the end cells:
  // [18, 19] x [-1, 0] mm lies wholly in cell (20, 1) = 0.
  const auto outside = load.overlap(0.018, 0.019, -1e-3, 0.0);
  ASSERT_EQ(outside.size(), 1u);
  EXPECT_EQ(outside[0].cell, 0u);
  EXPECT_NEAR(outside[0].weight, 1.0, 1e-15);
  // The force on the whole section is conserved: shares of the section's full extent in each
  // cell are the cells' volume fractions, summing to 1.
  double sum = 0;
  for (const auto& s : load.overlap(0.019, 0.023, 0.0, 6e-3)) sum += s.weight;
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(RecordedRingLoad, MalformedTablesAreRefusedWithTheLine) {
  const std::string header = "time_s,r0_m,z0_m,radial_m_s2,axial_m_s2\n";
  const struct {
    std::string text, expected;
  } bad[] = {
      {"time_s,r_m,z_m,radial,axial\n0,1,1,0,0\n", ":1: expected the header"},
      {header, "no data rows"},
      {header + "0,0.02,0.001,0\n", ":2: expected 5 values"},
      {header + "0,0.02,0.001,nan,0\n", ":2: 'nan' is not a finite number"},
      {header + "1e-6,0.02,0.001,0,0\n0,0.02,0.001,0,0\n", ":3: time_s decreases"},
      {header + "0,0.02,0.001,0,0\n0,0.02,0.003,0,0\n1e-6,0.02,0.003,0,0\n",
       ":4: the cell (0.020000, 0.003000) is not the one expected"},
      {header + "0,0.02,0.001,0,0\n0,0.02,0.003,0,0\n1e-6,0.02,0.001,0,0\n",
       "the last time has fewer cells"},
      {header + "0,0.02,0.001,0,0\n0,0.022,0.003,0,0\n", "not a grid"},
  };
  for (const auto& b : bad) {
    const std::string m = test::error_message([&] { load_of(b.text); });
    EXPECT_NE(m.find(b.expected), std::string::npos) << b.text << "\n-> " << m;
  }
  const std::string m =
      test::error_message([] { RecordedRingLoad::from_file("/nonexistent/ring_load.csv"); });
  EXPECT_NE(m.find("cannot open the recorded ring load '/nonexistent/ring_load.csv'"),
            std::string::npos)
      << m;
}

TEST(RecordedRingLoad, SelectedByNameNextToTheCaseAndTheBoreThenCarriesNoPressure) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ringfrag_ring_load_test";
  fs::create_directories(dir);
  std::ofstream(dir / "load.csv") << table_text();
  const fs::path case_file = dir / "case.prm";
  std::ofstream(case_file) << "subsection bore\nset loading = recorded load\n"
                              "set load file = load.csv\nend\n";
  const Parameters p = Parameters::from_file(case_file.string());
  const auto load = make_recorded_load(Scope(p, "bore"));
  ASSERT_NE(load, nullptr);
  EXPECT_NEAR(load->acceleration(1e-6, 0.022, 3e-3).radial, radial(4, 1e-6), 1e-6);
  EXPECT_EQ(make_bore_pressure(Scope(p, "bore"), 0.02, 0.0)->pressure(1e-6, 3e-3, 0.02), 0.0);
  // Other loadings: no recorded load.
  const Parameters a = Parameters::from_string("subsection bore\nset loading = analytic\nend\n");
  EXPECT_EQ(make_recorded_load(Scope(a, "bore")), nullptr);
  const Parameters none =
      Parameters::from_string("subsection bore\nset loading = recorded load\nend\n");
  const std::string m = test::error_message([&] { make_recorded_load(Scope(none, "bore")); });
  EXPECT_NE(m.find("'bore/load file' is needed"), std::string::npos) << m;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ringfrag
