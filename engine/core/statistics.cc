#include "core/statistics.h"

#include <algorithm>

#include "core/error.h"

namespace shaker {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) throw Error("percentile of no values");
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5));
  return v[i];
}

}  // namespace shaker
