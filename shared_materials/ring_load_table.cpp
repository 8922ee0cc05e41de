#include "shared_materials/ring_load_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "shared_materials/parameters.hpp"
#include "shared_materials/table_text.hpp"

namespace ringfrag {
namespace {

constexpr const char* kHeader = "time_s,r0_m,z0_m,radial_m_s2,axial_m_s2";

bool strictly_increasing(const std::vector<double>& x) {
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) return false;
  }
  return true;
}

/// The boundaries of the cells centred at x: midway between centres, the end cells as far
/// beyond their centres as halfway to the neighbour (one cell: +-1 m, all of space).
std::vector<double> cell_edges(const std::vector<double>& x) {
  std::vector<double> edges(x.size() + 1);
  for (std::size_t i = 1; i < x.size(); ++i) edges[i] = 0.5 * (x[i - 1] + x[i]);
  edges.front() = x.size() > 1 ? x.front() - (edges[1] - x.front()) : x.front() - 1.0;
  edges.back() = x.size() > 1 ? x.back() + (x.back() - edges[x.size() - 1]) : x.back() + 1.0;
  return edges;
}

/// The overlap of [lo, hi] with each cell between `edges`, measured by `measure(a, b)` of the
/// common interval, the end cells taking what lies beyond the ends; empty cells left out.
template <class Measure>
std::vector<std::pair<std::size_t, double>> overlaps(const std::vector<double>& edges, double lo,
                                                     double hi, Measure measure) {
  std::vector<std::pair<std::size_t, double>> out;
  const std::size_t n = edges.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::max(lo, i == 0 ? -INFINITY : edges[i]);
    const double b = std::min(hi, i + 1 == n ? INFINITY : edges[i + 1]);
    if (b > a) out.push_back({i, measure(a, b)});
  }
  return out;
}

/// A table being read, line by line: the header, then rows of five numbers; the first time's
/// cells set the grid the others must repeat.
class RowReader {
 public:
  explicit RowReader(const std::string& origin) : origin_(origin) {}
  /// One line without its white space, neither blank nor a comment, at line number `line`.
  void line(const std::string& text, int line) {
    line_ = line;
    if (!header_seen_) {
      if (text != kHeader) {
        fail("expected the header '" + std::string(kHeader) + "', found '" + text + "'");
      }
      header_seen_ = true;
      return;
    }
    const std::vector<std::string> fields = table_text::split_commas(text);
    if (fields.size() != 5) fail("expected 5 values, found " + std::to_string(fields.size()));
    double v[5];
    for (int k = 0; k < 5; ++k) {
      if (!parse_finite_number(fields[k], v[k])) fail("'" + fields[k] + "' is not a finite number");
    }
    row(v);
  }
  RecordedRingLoad finish(int line) {
    line_ = line;
    if (!header_seen_) throw InputError(origin_ + ": no header line '" + kHeader + "'");
    if (times_.empty()) fail("no data rows after the header");
    if (column_ != cells_.size()) fail("the last time has fewer cells than the first");
    std::vector<double> r0, z0;
    for (const auto& [r, z] : cells_) {
      if (r0.empty() || r != r0.back()) r0.push_back(r);
      if (r0.size() == 1) z0.push_back(z);
    }
    if (r0.size() * z0.size() != cells_.size() || !strictly_increasing(r0) ||
        !strictly_increasing(z0)) {
      fail("the cells are not a grid sorted by r0, then z0 (every r0 with the same z0 values)");
    }
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      if (!same_cell(cells_[c], r0[c / z0.size()], z0[c % z0.size()]))
        fail("the cells are not a grid sorted by r0, then z0");
    }
    return RecordedRingLoad(std::move(times_), std::move(r0), std::move(z0), std::move(values_));
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(origin_ + ":" + std::to_string(line_) + ": " + what +
                     " (recorded ring load: header '" + kHeader +
                     "', rows sorted by time, the same cells at every time)");
  }
  void row(const double v[5]) {
    if (times_.empty() || v[0] != times_.back()) start_time(v[0]);
    if (times_.size() == 1) {
      cells_.push_back({v[1], v[2]});
    } else if (column_ >= cells_.size() || !same_cell(cells_[column_], v[1], v[2])) {
      fail("the cell (" + std::to_string(v[1]) + ", " + std::to_string(v[2]) +
           ") is not the one expected at this position of the time's rows (as at the first time)");
    }
    values_.push_back(v[3]);
    values_.push_back(v[4]);
    ++column_;
  }
  void start_time(double t) {
    if (!times_.empty() && !(t > times_.back())) fail("time_s decreases");
    if (times_.size() > 1 && column_ != cells_.size())
      fail("a time has fewer cells than the first");
    times_.push_back(t);
    column_ = 0;
  }
  static bool same_cell(const std::pair<double, double>& c, double r, double z) {
    const double tolerance = 1e-9 * std::max({std::fabs(c.first), std::fabs(c.second), 1e-3});
    return std::fabs(c.first - r) <= tolerance && std::fabs(c.second - z) <= tolerance;
  }
  std::string origin_;
  int line_ = 0;
  bool header_seen_ = false;
  std::vector<double> times_, values_;
  std::vector<std::pair<double, double>> cells_;
  std::size_t column_ = 0;
};

}  // namespace

RecordedRingLoad::RecordedRingLoad(std::vector<double> times, std::vector<double> r0,
                                   std::vector<double> z0, std::vector<double> values)
    : times_(std::move(times)), r0_(std::move(r0)), z0_(std::move(z0)), values_(std::move(values)) {
  if (times_.empty() || r0_.empty() || z0_.empty() ||
      values_.size() != 2 * times_.size() * r0_.size() * z0_.size()) {
    throw InputError("recorded ring load: need at least one time and cell, and two values each");
  }
  if (!strictly_increasing(times_) || !strictly_increasing(r0_) || !strictly_increasing(z0_))
    throw InputError("recorded ring load: times, r0 and z0 must increase strictly");
  r_edges_ = cell_edges(r0_);
  z_edges_ = cell_edges(z0_);
}

RecordedRingLoad RecordedRingLoad::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open the recorded ring load '" + path + "'");
  return from_stream(in, path);
}

RecordedRingLoad RecordedRingLoad::from_stream(std::istream& in, const std::string& origin) {
  RowReader reader(origin);
  std::string raw;
  int line_number = 0;
  while (std::getline(in, raw)) {
    ++line_number;
    const std::string line = table_text::without_spaces(raw);
    if (!line.empty() && line[0] != '#') reader.line(line, line_number);
  }
  return reader.finish(line_number);
}

std::vector<RecordedRingLoad::CellWeight> RecordedRingLoad::overlap(double r_lo, double r_hi,
                                                                    double z_lo,
                                                                    double z_hi) const {
  // Volume shares: int r dr over the radial overlap times the axial overlap. A degenerate range
  // (a point) falls in the cell holding it.
  const double dr = std::max(r_hi - r_lo, 1e-12), dz = std::max(z_hi - z_lo, 1e-12);
  const double r_mid = 0.5 * (r_lo + r_hi), z_mid = 0.5 * (z_lo + z_hi);
  const auto radial = overlaps(r_edges_, r_mid - 0.5 * dr, r_mid + 0.5 * dr,
                               [](double a, double b) { return 0.5 * (b * b - a * a); });
  const auto axial = overlaps(z_edges_, z_mid - 0.5 * dz, z_mid + 0.5 * dz,
                              [](double a, double b) { return b - a; });
  std::vector<CellWeight> shares;
  double total = 0;
  for (const auto& [i, wr] : radial) {
    for (const auto& [k, wz] : axial) {
      shares.push_back({i * z0_.size() + k, wr * wz});
      total += wr * wz;
    }
  }
  for (CellWeight& s : shares) s.weight /= total;
  return shares;
}

RingLoadSample RecordedRingLoad::at(std::size_t i, const std::vector<CellWeight>& shares) const {
  const std::size_t cells = r0_.size() * z0_.size();
  RingLoadSample g;
  for (const CellWeight& s : shares) {
    const double* v = &values_[2 * (i * cells + s.cell)];
    g.radial += s.weight * v[0];
    g.axial += s.weight * v[1];
  }
  return g;
}

RingLoadSample RecordedRingLoad::acceleration(double time,
                                              const std::vector<CellWeight>& shares) const {
  if (time < times_.front()) return {};
  if (time >= times_.back()) return at(times_.size() - 1, shares);
  const auto [i, w] = table_text::bracket(times_, time);
  const RingLoadSample a = at(i, shares), b = at(i + 1, shares);
  return {(1 - w) * a.radial + w * b.radial, (1 - w) * a.axial + w * b.axial};
}

RingLoadSample RecordedRingLoad::acceleration(double time, double r0, double z0) const {
  return acceleration(time, overlap(r0, r0, z0, z0));
}

}  // namespace ringfrag
