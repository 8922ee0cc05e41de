#include "shared_materials/bore_pressure_table.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "shared_materials/parameters.hpp"
#include "shared_materials/table_text.hpp"

namespace ringfrag {
using table_text::bracket;
using table_text::split_commas;
using table_text::without_spaces;

TabulatedBorePressure::TabulatedBorePressure(std::vector<double> times, std::vector<double> z,
                                             std::vector<double> pressure)
    : times_(std::move(times)), z_(std::move(z)), pressure_(std::move(pressure)) {
  if (times_.empty() || z_.empty() || pressure_.size() != times_.size() * z_.size()) {
    throw InputError(
        "bore pressure table: need at least one time and one z, and one pressure "
        "per (time, z)");
  }
  for (const auto* axis : {&times_, &z_}) {
    for (std::size_t i = 1; i < axis->size(); ++i) {
      if (!((*axis)[i] > (*axis)[i - 1])) {
        throw InputError("bore pressure table: times and z values must increase strictly");
      }
    }
  }
}

TabulatedBorePressure TabulatedBorePressure::from_file(const std::string& path,
                                                       const std::string& coordinate) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open bore pressure table '" + path + "'");
  return from_stream(in, path, coordinate);
}

TabulatedBorePressure TabulatedBorePressure::from_stream(std::istream& in,
                                                         const std::string& origin,
                                                         const std::string& coordinate) {
  const std::string header = "time_s," + coordinate + ",pressure_pa";
  std::vector<double> times, z, pressure;
  std::string raw;
  int line_number = 0;
  bool header_seen = false;
  std::size_t column = 0;  // position of the current row within its time's z set
  auto fail = [&](const std::string& what) {
    throw InputError(origin + ":" + std::to_string(line_number) + ": " + what +
                     " (pressure table: header '" + header + "', rows sorted by time then " +
                     coordinate + ", the same " + coordinate + " values at every time)");
  };
  while (std::getline(in, raw)) {
    ++line_number;
    const std::string line = without_spaces(raw);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split_commas(line);
    if (!header_seen) {
      if (fields != std::vector<std::string>{"time_s", coordinate, "pressure_pa"}) {
        fail("expected the header '" + header + "', found '" + line + "'");
      }
      header_seen = true;
      continue;
    }
    if (fields.size() != 3) fail("expected 3 values, found " + std::to_string(fields.size()));
    double v[3];
    for (int k = 0; k < 3; ++k) {
      if (!parse_finite_number(fields[k], v[k])) fail("'" + fields[k] + "' is not a finite number");
    }
    const bool new_time = times.empty() || v[0] != times.back();
    if (new_time) {
      if (!times.empty() && !(v[0] > times.back())) fail("time_s decreases");
      if (times.size() > 1 && column != z.size()) {
        fail("the previous time has " + std::to_string(column) + " z values, the first time " +
             std::to_string(z.size()));
      }
      times.push_back(v[0]);
      column = 0;
    }
    if (times.size() == 1) {
      if (!z.empty() && !(v[1] > z.back())) fail(coordinate + " does not increase within a time");
      z.push_back(v[1]);
    } else {
      const double range = z.back() - z.front();
      const double tolerance = 1e-9 * (range > 0 ? range : std::max(std::fabs(z.front()), 1.0));
      if (column >= z.size() || std::fabs(v[1] - z[column]) > tolerance) {
        fail(coordinate + " = " + fields[1] +
             " is not the value expected at this position of the time's set (as at the first "
             "time)");
      }
    }
    pressure.push_back(v[2]);
    ++column;
  }
  if (!header_seen) {
    throw InputError(origin + ": no header line '" + header + "' (empty pressure table)");
  }
  if (times.empty()) fail("no data rows after the header");
  if (column != z.size()) {
    fail("the last time has " + std::to_string(column) + " z values, the first time " +
         std::to_string(z.size()));
  }
  return TabulatedBorePressure(std::move(times), std::move(z), std::move(pressure));
}

double TabulatedBorePressure::at_time(std::size_t i, double z) const {
  const double zc = std::clamp(z, z_.front(), z_.back());
  const auto [j, w] = bracket(z_, zc);
  const double* row = &pressure_[i * z_.size()];
  return w == 0 ? row[j] : (1 - w) * row[j] + w * row[j + 1];
}

double TabulatedBorePressure::pressure(double time, double z, double /*current_radius*/) const {
  if (time < times_.front()) return 0.0;
  if (time >= times_.back()) return at_time(times_.size() - 1, z);
  const auto [i, w] = bracket(times_, time);
  return (1 - w) * at_time(i, z) + w * at_time(i + 1, z);
}

}  // namespace ringfrag
