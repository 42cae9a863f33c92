#include "core/hermite.h"

#include <algorithm>
#include <cmath>

namespace shaker {

double clamped_tangent(double slope_before, double slope_after, double chord) {
  if (slope_before * slope_after <= 0.0) return 0.0;
  const double limit = 3.0 * std::min(std::abs(slope_before), std::abs(slope_after));
  return std::clamp(chord, -limit, limit);
}

size_t find_segment(std::span<const double> times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const size_t k = it == times.begin() ? 0 : size_t(it - times.begin()) - 1;
  return std::min(k, times.size() - 2);
}

}  // namespace shaker
