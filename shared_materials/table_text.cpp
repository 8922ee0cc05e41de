#include "shared_materials/table_text.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace ringfrag::table_text {

std::string without_spaces(std::string line) {
  line.erase(std::remove_if(line.begin(), line.end(),
                            [](unsigned char c) { return std::isspace(c) != 0; }),
             line.end());
  return line;
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

std::pair<std::size_t, double> bracket(const std::vector<double>& x, double value) {
  if (x.size() == 1) return {0, 0.0};
  std::size_t i = std::upper_bound(x.begin(), x.end(), value) - x.begin();
  i = std::min(std::max<std::size_t>(i, 1), x.size() - 1) - 1;
  return {i, (value - x[i]) / (x[i + 1] - x[i])};
}

}  // namespace ringfrag::table_text
