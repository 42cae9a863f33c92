#include "core/math.h"

#include <cmath>

namespace shaker {

Quat quat_exp(const Vec3& v) {
  const double theta = glm::length(v);
  // sin(theta/2)/theta by its Taylor series near zero to stay accurate (Grassia 1998).
  if (theta < 1e-6) {
    const double k = 0.5 - theta * theta / 48.0;
    return Quat(1.0 - theta * theta / 8.0, k * v.x, k * v.y, k * v.z);
  }
  double s, c;
  ::sincos(0.5 * theta, &s, &c);  // one call for both: clip evaluation is trig-bound
  const double k = s / theta;
  return Quat(c, k * v.x, k * v.y, k * v.z);
}

Vec3 quat_log(const Quat& q_in) {
  const Quat q = canonical(q_in);
  const Vec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-12) return 2.0 * v;  // first order: theta ~ 2 s
  const double theta = 2.0 * std::atan2(s, q.w);
  return v * (theta / s);
}

Quat axis_angle(const Vec3& axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return Quat(std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s);
}

Quat canonical(const Quat& q) { return q.w < 0.0 ? -q : q; }

Quat slerp(const Quat& a, const Quat& b_in, double u) {
  double c = glm::dot(a, b_in);
  Quat b = b_in;
  if (c < 0.0) {
    b = -b;
    c = -c;
  }
  if (u == 1.0) return b;
  if (c > 1.0 - 1e-12) {
    return glm::normalize(a * (1.0 - u) + b * u);
  }
  // a cos(u theta) + e sin(u theta), e the unit quaternion orthogonal to a towards b: one
  // atan2 and one sincos instead of acos and three sines.
  const Quat perp = b - a * c;
  const double s = glm::length(perp);
  const double theta = std::atan2(s, c);
  double su, cu;
  ::sincos(u * theta, &su, &cu);
  return a * cu + perp * (su / s);
}

double rotation_angle(const Quat& q) {
  const Quat c = canonical(q);
  const double s = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
  return 2.0 * std::atan2(s, c.w);
}

double angle_between(const Quat& a, const Quat& b) { return rotation_angle(glm::conjugate(a) * b); }

bool is_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool is_finite(const Quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

}  // namespace shaker
