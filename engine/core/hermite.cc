#include "core/hermite.h"

#include <algorithm>

namespace shaker {

size_t find_segment(std::span<const double> times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const size_t k = it == times.begin() ? 0 : size_t(it - times.begin()) - 1;
  return std::min(k, times.size() - 2);
}

}  // namespace shaker
