// The displacement curve of one motion curve in a space-warp (thesis 4.3.2.1, A.4): a cubic
// Hermite spline through displacement keys in R^3 (a position offset, or the rotation vector of
// a quaternion displacement). Each key chooses how its neighbours' tangents react to it (thesis
// figures 4.2-4.3); segments shorter than a minimum spacing are linear (thesis A.4: closer than
// 3 frames). Outside its keys the curve holds the first/last displacement.
#pragma once

#include <vector>

#include "core/math.h"

namespace shaker {

enum class WarpTangents {
  kSmooth,  // standard C1 Catmull-Rom: anticipation/overshoot next to the key (figure 4.2)
  kG1,      // neighbours keep their outside tangents; inside tangents are those scaled (4.3C)
  kBroken,  // neighbours keep their outside tangents; inside ones are Catmull-Rom (4.3B)
  // Catmull-Rom clamped per coordinate so that the displacement never overshoots the key (zero
  // where it turns or holds beside it, at most three times the slower side's slope: Fritsch and
  // Carlson's monotone condition) — a goal reached and held arrives without sliding past.
  kClamped,
};

struct DisplacementKey {
  double time = 0.0;
  Vec3 value{0.0};
  WarpTangents tangents = WarpTangents::kSmooth;
};

class DisplacementCurve {
 public:
  DisplacementCurve() = default;
  // Keys need strictly increasing finite times and finite values (checked by the space-warp,
  // which names the curve in its errors). `linear_below`: segments shorter than this many
  // seconds interpolate linearly; `g1_scale`: inside/outside tangent ratio of kG1 keys.
  DisplacementCurve(const std::vector<DisplacementKey>& keys, double linear_below, double g1_scale);

  bool empty() const { return times_.empty(); }
  Vec3 at(double t) const;
  const std::vector<double>& times() const { return times_; }

 private:
  struct Segment {
    Vec3 a, b, c, p0;  // p(s) = p0 + ((a s + b) s + c) s, s in [0, 1]
    double t0, inv_h;
  };
  std::vector<double> times_;
  std::vector<Vec3> values_;
  std::vector<Segment> segments_;
};

}  // namespace shaker
