#include "skeleton/ball_socket.h"

#include <algorithm>
#include <cmath>

namespace shaker {

Quat swing_twist_to_quat(const SwingTwist& st) {
  return quat_exp(Vec3(st.sx, 0.0, st.sz)) * axis_angle(Vec3(0, 1, 0), st.twist);
}

SwingTwist swing_twist_from_quat(const Quat& q_in) {
  const Quat q = canonical(q_in);
  // For q = swing * twist with the swing axis in XZ, (q.w, q.y) is parallel to the twist.
  const double n = std::sqrt(q.w * q.w + q.y * q.y);
  Quat twist = identity_quat();
  if (n > 1e-12) twist = Quat(q.w / n, 0.0, q.y / n, 0.0);
  const Quat swing = q * glm::conjugate(twist);
  const Vec3 s = quat_log(swing);
  SwingTwist st;
  st.twist = 2.0 * std::atan2(twist.y, twist.w);
  if (st.twist > kPi) st.twist -= 2.0 * kPi;
  if (st.twist < -kPi) st.twist += 2.0 * kPi;
  st.sx = s.x;
  st.sz = s.z;
  return st;
}

namespace {

double half_axis(double v, double lo, double hi) { return v >= 0.0 ? hi : -lo; }

// Nearest point on the ellipse (x/a)^2 + (y/b)^2 = 1 to (x, y) in the first quadrant: the root
// t > 0 of the Lagrange condition f(t) = (ax/(t+a²))² + (by/(t+b²))² − 1 = 0 (Eberly). f is
// convex and decreasing there, so Newton's method from a point left of the root climbs to it
// monotonically without overshooting (a few steps where bisection took fifty).
void nearest_on_ellipse(double a, double b, double x, double y, double& ox, double& oy) {
  // Called only for points outside the ellipse, so on an axis the nearest point is the vertex.
  if (y <= 0.0) {
    ox = a;
    oy = 0.0;
    return;
  }
  if (x <= 0.0) {
    ox = 0.0;
    oy = b;
    return;
  }
  const double a2 = a * a, b2 = b * b, ax = a * x, by = b * y;
  // The root lies beyond both ax − a² and by − b² (each term of f is at most 1 there).
  double t = std::max({0.0, ax - a2, by - b2});
  for (int i = 0; i < 100; ++i) {
    const double u = ax / (t + a2), v = by / (t + b2);
    const double f = u * u + v * v - 1.0;
    if (!(f > 0.0)) break;
    const double df = -2.0 * (u * u / (t + a2) + v * v / (t + b2));
    const double step = -f / df;
    if (!(step > 1e-16 * (t + std::min(a2, b2)))) break;
    t += step;
  }
  ox = a * a * x / (t + a * a);
  oy = b * b * y / (t + b * b);
  // Land exactly on or inside the boundary despite rounding.
  const double m = (ox / a) * (ox / a) + (oy / b) * (oy / b);
  if (m > 1.0) {
    const double s = 1.0 / std::sqrt(m);
    ox *= s;
    oy *= s;
  }
}

}  // namespace

double swing_ellipse_measure(const SwingBounds& b, double sx, double sz) {
  const double ax = half_axis(sx, b.sx_min, b.sx_max);
  const double az = half_axis(sz, b.sz_min, b.sz_max);
  // A zero half-axis admits only zero on that side.
  double m = 0.0;
  if (sx != 0.0) m += ax > 0.0 ? (sx / ax) * (sx / ax) : HUGE_VAL;
  if (sz != 0.0) m += az > 0.0 ? (sz / az) * (sz / az) : HUGE_VAL;
  return m;
}

void clamp_swing(const SwingBounds& b, double& sx, double& sz) {
  if (swing_ellipse_measure(b, sx, sz) <= 1.0) return;
  const double ax = half_axis(sx, b.sx_min, b.sx_max);
  const double az = half_axis(sz, b.sz_min, b.sz_max);
  if (ax <= 0.0 || az <= 0.0) {
    // Degenerate quadrant: a segment along the remaining axis.
    if (ax <= 0.0) sx = 0.0;
    if (az <= 0.0) sz = 0.0;
    sx = std::clamp(sx, b.sx_min, b.sx_max);
    sz = std::clamp(sz, b.sz_min, b.sz_max);
    return;
  }
  double ox, oz;
  nearest_on_ellipse(ax, az, std::fabs(sx), std::fabs(sz), ox, oz);
  sx = std::copysign(ox, sx);
  sz = std::copysign(oz, sz);
}

}  // namespace shaker
