// Small pieces shared by the readers of recorded tables (bore_pressure_table.cpp,
// ring_load_table.cpp): CSV lines without white space, their fields, and the bracketing of a
// value in a sorted axis for linear interpolation.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace ringfrag::table_text {

/// The line without its white space (spaces, tabs, a Windows line end): "0, 1e-3" is "0,1e-3".
std::string without_spaces(std::string line);

/// The comma-separated fields of `line` (a trailing comma gives a last empty field).
std::vector<std::string> split_commas(const std::string& line);

/// Index i with x[i] <= value < x[i + 1] (x sorted, value inside [x.front(), x.back()]) and the
/// weight of x[i + 1]; one point: (0, 0).
std::pair<std::size_t, double> bracket(const std::vector<double>& x, double value);

}  // namespace ringfrag::table_text
