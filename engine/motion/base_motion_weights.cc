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

namespace {

// Two lattice coordinates closer than this (in the axis' own unit) are the same value: annotations
// are written with a few decimals.
constexpr double kSameValue = 1e-3;

// The distinct values of one axis, ascending.
std::vector<double> axis_values(std::span<const Vec3> samples, int axis) {
  std::vector<double> v;
  for (const Vec3& s : samples) v.push_back(s[axis]);
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v) {
    if (out.empty() || x - out.back() > kSameValue) out.push_back(x);
  }
  return out;
}

// The lattice cell along one axis: its two values and the query's fraction between them.
struct AxisCell {
  double lo = 0.0, hi = 0.0, f = 0.0;
};

AxisCell axis_cell(const std::vector<double>& values, double q) {
  if (values.size() == 1) return {values[0], values[0], 0.0};
  q = std::clamp(q, values.front(), values.back());
  size_t i = 0;
  while (i + 2 < values.size() && q > values[i + 1]) ++i;
  return {values[i], values[i + 1], (q - values[i]) / (values[i + 1] - values[i])};
}

}  // namespace

std::vector<MotionWeight> lattice_weights(std::span<const Vec3> samples, const Vec3& query) {
  if (samples.empty()) throw Error("lattice weights: no samples");
  if (!is_finite(query)) throw Error("lattice weights: the query is not finite");
  for (const Vec3& s : samples) {
    if (!is_finite(s)) throw Error("lattice weights: a sample is not finite");
  }
  AxisCell cells[3];
  for (int a = 0; a < 3; ++a) cells[a] = axis_cell(axis_values(samples, a), query[a]);
  std::vector<MotionWeight> out;
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 at;
    double w = 1.0;
    for (int a = 0; a < 3; ++a) {
      const bool high = (corner >> a) & 1;
      at[a] = high ? cells[a].hi : cells[a].lo;
      w *= high ? cells[a].f : 1.0 - cells[a].f;
    }
    if (w <= 0.0) continue;
    int index = -1;
    for (size_t i = 0; i < samples.size() && index < 0; ++i) {
      const Vec3 off = glm::abs(samples[i] - at);
      if (std::max({off.x, off.y, off.z}) <= kSameValue) index = int(i);
    }
    if (index < 0) {
      throw Error("lattice weights: no sample at " + format_number(at.x) + "," +
                  format_number(at.y) + "," + format_number(at.z) + " (an incomplete lattice)");
    }
    out.push_back({index, w});
  }
  std::stable_sort(out.begin(), out.end(), [](const MotionWeight& a, const MotionWeight& b) {
    return a.weight > b.weight || (a.weight == b.weight && a.index < b.index);
  });
  return out;
}

}  // namespace shaker::motion
