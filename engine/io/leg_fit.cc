#include "io/leg_fit.h"

#include <algorithm>
#include <cmath>

#include "io/footsteps.h"
#include "io/retarget.h"

namespace shaker {

LegFit fit_leg(const Quat& wanted_thigh, const Vec3& hip, const Vec3& ankle,
               const Vec3& knee_offset, const Vec3& ankle_offset, const Joint& knee) {
  const Vec3 axis = unit_axis(knee.axes[0]);
  const double l1 = glm::length(knee_offset), l2 = glm::length(ankle_offset);
  const double reach = glm::length(ankle - hip);
  // |K + R(theta) a|^2 = l1^2 + l2^2 + 2 l1 l2 cos(theta) for a leg straight at theta = 0.
  const double c = std::clamp((reach * reach - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  const Range& lim = knee.limits[0];
  double theta = std::acos(c);
  if (lim.max <= 0.0) theta = -theta;  // a knee that bends the other way
  theta = std::clamp(theta, lim.min, lim.max);
  LegFit fit{wanted_thigh, theta};
  const Vec3 to_ankle = knee_offset + axis_angle(axis, theta) * ankle_offset;
  const Vec3 have = wanted_thigh * to_ankle, want = ankle - hip;
  if (glm::length(have) < 1e-12 || glm::length(want) < 1e-12) return fit;
  fit.thigh_world =
      glm::normalize(rotation_between(glm::normalize(have), glm::normalize(want)) * wanted_thigh);
  return fit;
}

// How much farther from none the solution continuous with the previous frame may be.
constexpr double kPitchHysteresis = 20.0 * kDegToRad;

FootPitch pitch_foot(const Quat& foot_world, const Vec3& ankle, const Vec3& ball_offset,
                     double ball_height, double previous_turn) {
  const Vec3 k = foot_world * Vec3(1, 0, 0), v = foot_world * ball_offset;
  // Rodrigues: the height of R(k, phi) v is a cos(phi) + b sin(phi) + c.
  const double kv = glm::dot(k, v);
  const double a = v.y - k.y * kv, b = glm::cross(k, v).y, c = k.y * kv;
  const double r = std::hypot(a, b);
  if (r < 1e-12) return {foot_world, 0.0};
  const double delta = std::atan2(b, a);
  const double spread = std::acos(std::clamp((ball_height - ankle.y - c) / r, -1.0, 1.0));
  auto wrap = [](double x) { return std::remainder(x, 2.0 * kPi); };
  const double p1 = wrap(delta + spread), p2 = wrap(delta - spread);
  // The two solutions swap order where they are about as far from none (07_01's right foot
  // flipped 42 degrees mid-swing so): while they are within kPitchHysteresis of that, the one
  // nearer the previous frame's keeps the foot whole; beyond it the one nearer none (followed
  // further, a foot wound round to its limits: 101 degrees of clamping in 49_04).
  const bool first = std::abs(p1) <= std::abs(p2);
  const double near_none = first ? p1 : p2, far = first ? p2 : p1;
  const bool follow =
      std::abs(far) - std::abs(near_none) < kPitchHysteresis &&
      std::abs(wrap(far - previous_turn)) < std::abs(wrap(near_none - previous_turn));
  const double phi = follow ? far : near_none;
  return {glm::normalize(axis_angle(k, phi) * foot_world), phi};
}

double toes_above_floor(const Bodypart& toes, const Transform& foot_world, double angle) {
  const Vec3 axis = unit_axis(toes.joint.axes[0]);
  auto low = [&](double a) {
    return lowest_point(
        toes, Transform{foot_world.apply(toes.offset), foot_world.rotation * axis_angle(axis, a)});
  };
  if (low(angle) >= 0.0) return angle;
  const Range& lim = toes.joint.limits[0];
  const double lift = low(lim.min) > low(lim.max) ? lim.min : lim.max;
  if (low(lift) <= 0.0) return lift;
  double in = angle, out = lift;  // low(in) < 0 <= low(out)
  for (int i = 0; i < 30; ++i) {  // to 1.5e-9 rad
    const double mid = 0.5 * (in + out);
    (low(mid) < 0.0 ? in : out) = mid;
  }
  return out;
}

}  // namespace shaker
