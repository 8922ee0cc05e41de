#include "fem/erosion.hpp"

#include <algorithm>

namespace ringfrag::fem {

int failed_point_count(const std::array<MaterialState, kPoints>& points, int used) {
  return static_cast<int>(std::count_if(points.begin(), points.begin() + used,
                                        [](const MaterialState& s) { return s.failed; }));
}

bool erodes_by_failure(const std::array<MaterialState, kPoints>& points, int failed_points,
                       int used) {
  return failed_point_count(points, used) >= failed_points;
}

}  // namespace ringfrag::fem
