#include "clip/displacement_curve.h"

#include "core/hermite.h"

namespace shaker {

namespace {

// Slope of the chord from key a to key b (zero when they coincide: a one-key neighbourhood).
Vec3 chord(const std::vector<DisplacementKey>& k, size_t a, size_t b) {
  if (a == b) return Vec3(0.0);
  return (k[b].value - k[a].value) / (k[b].time - k[a].time);
}

}  // namespace

DisplacementCurve::DisplacementCurve(const std::vector<DisplacementKey>& keys, double linear_below,
                                     double g1_scale) {
  const size_t n = keys.size();
  for (const DisplacementKey& k : keys) {
    times_.push_back(k.time);
    values_.push_back(k.value);
  }
  if (n < 2) return;
  auto special = [&](size_t i) {
    return keys[i].tangents == WarpTangents::kG1 || keys[i].tangents == WarpTangents::kBroken;
  };
  // Per key: the tangent used on its left segment and on its right one.
  std::vector<Vec3> left(n), right(n);
  for (size_t j = 0; j < n; ++j) {
    const size_t prev = j == 0 ? 0 : j - 1, next = j + 1 < n ? j + 1 : n - 1;
    const Vec3 full = chord(keys, prev, next);  // Catmull-Rom with every key
    // The "outside" tangent: Catmull-Rom as if the special neighbours were absent.
    size_t a = prev, b = next;
    if (j > 0 && special(j - 1)) a = j >= 2 ? j - 2 : j;
    if (j + 1 < n && special(j + 1)) b = j + 2 < n ? j + 2 : j;
    const Vec3 outside = chord(keys, a, b);
    auto inside = [&](size_t nb) {
      return keys[nb].tangents == WarpTangents::kG1 ? outside * g1_scale : full;
    };
    left[j] = j > 0 && special(j - 1) ? inside(j - 1) : outside;
    right[j] = j + 1 < n && special(j + 1) ? inside(j + 1) : outside;
    if (keys[j].tangents == WarpTangents::kClamped && j > 0 && j + 1 < n) {
      const Vec3 before = chord(keys, j - 1, j), after = chord(keys, j, j + 1);
      for (int c = 0; c < 3; ++c) {
        left[j][c] = clamped_tangent(before[c], after[c], left[j][c]);
        right[j][c] = clamped_tangent(before[c], after[c], right[j][c]);
      }
    }
  }
  for (size_t k = 0; k + 1 < n; ++k) {
    const double h = times_[k + 1] - times_[k];
    const Vec3 p0 = values_[k], p1 = values_[k + 1];
    Vec3 m0 = right[k] * h, m1 = left[k + 1] * h;
    if (h < linear_below) m0 = m1 = p1 - p0;  // too close for a cubic: linear (thesis A.4)
    const Vec3 d = p1 - p0;
    segments_.push_back({-2.0 * d + m0 + m1, 3.0 * d - 2.0 * m0 - m1, m0, p0, times_[k], 1.0 / h});
  }
}

Vec3 DisplacementCurve::at(double t) const {
  if (times_.empty()) return Vec3(0.0);
  if (times_.size() == 1 || !(t > times_.front())) return values_.front();
  if (t >= times_.back()) return values_.back();
  const size_t k = find_segment(times_, t);
  if (t == times_[k]) return values_[k];
  const Segment& s = segments_[k];
  const double u = (t - s.t0) * s.inv_h;
  return s.p0 + ((s.a * u + s.b) * u + s.c) * u;
}

}  // namespace shaker
