#include "motion/base_motion_weights.h"

#include <algorithm>

#include "core/error.h"

namespace shaker::motion {

namespace {

// Closer than this (metres in parameter space) a sample is the query itself.
constexpr double kCoincident = 1e-9;

}  // namespace

std::vector<MotionWeight> scattered_weights(std::span<const Vec3> samples, const Vec3& query,
                                            int neighbours) {
  if (samples.empty()) throw Error("scattered weights: no samples");
  if (neighbours < 1) throw Error("scattered weights: expected at least 1 neighbour");
  if (!is_finite(query)) throw Error("scattered weights: the query is not finite");
  std::vector<std::pair<double, int>> by_distance;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (!is_finite(samples[i])) throw Error("scattered weights: a sample is not finite");
    by_distance.push_back({glm::length(samples[i] - query), int(i)});
  }
  std::sort(by_distance.begin(), by_distance.end());
  if (by_distance.front().first < kCoincident) return {{by_distance.front().second, 1.0}};
  const size_t k = std::min(size_t(neighbours), by_distance.size());
  // With no (k+1)-th sample, R lies beyond the farthest so that every sample counts.
  const double radius =
      k < by_distance.size() ? by_distance[k].first : 2.0 * by_distance.back().first;
  std::vector<MotionWeight> out;
  double total = 0.0;
  for (size_t i = 0; i < k; ++i) {
    const double d = by_distance[i].first;
    const double u = std::max(0.0, radius - d) / (radius * d);
    if (u * u <= 0.0) continue;
    out.push_back({by_distance[i].second, u * u});
    total += u * u;
  }
  if (out.empty()) return {{by_distance.front().second, 1.0}};
  for (MotionWeight& w : out) w.weight /= total;
  std::stable_sort(out.begin(), out.end(), [](const MotionWeight& a, const MotionWeight& b) {
    return a.weight > b.weight || (a.weight == b.weight && a.index < b.index);
  });
  return out;
}

}  // namespace shaker::motion
