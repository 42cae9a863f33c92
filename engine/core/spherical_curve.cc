#include "core/spherical_curve.h"

#include <cmath>

namespace shaker {

namespace {

// Slower than this (rad/s) a segment between two keys is a hold.
constexpr double kHoldSpeed = 1e-9;

}  // namespace

std::vector<Quat> align_hemispheres(std::span<const Quat> keys) {
  std::vector<Quat> q(keys.begin(), keys.end());
  for (size_t i = 1; i < q.size(); ++i) {
    if (glm::dot(q[i - 1], q[i]) < 0.0) q[i] = -q[i];
  }
  return q;
}

std::vector<Vec3> key_angular_velocities(std::span<const double> times, std::span<const Quat> q) {
  const size_t n = q.size();
  std::vector<Vec3> w(n, Vec3(0.0));
  for (size_t i = 1; i + 1 < n; ++i) {
    // The angular velocities of the segments either side (each rotation's axis is the same in
    // key i's frame as in its neighbour's).
    const Vec3 before = quat_log(glm::conjugate(q[i - 1]) * q[i]) / (times[i] - times[i - 1]);
    const Vec3 after = quat_log(glm::conjugate(q[i]) * q[i + 1]) / (times[i + 1] - times[i]);
    // A key beside a hold is a rest point: a non-zero tangent there would overshoot into the
    // hold (a held arm rising before it lowers).
    if (glm::length(before) <= kHoldSpeed || glm::length(after) <= kHoldSpeed) continue;
    const Vec3 chord = quat_log(glm::conjugate(q[i - 1]) * q[i + 1]);
    // The chord's rotation expressed in key i's frame.
    const Vec3 in_i = glm::conjugate(glm::conjugate(q[i - 1]) * q[i]) * chord;
    w[i] = in_i / (times[i + 1] - times[i - 1]);
  }
  return w;
}

std::vector<SphericalSegment> spherical_controls(std::span<const double> times,
                                                 std::span<const Quat> keys, std::vector<Quat>& q) {
  q = align_hemispheres(keys);
  const size_t n = q.size();
  const std::vector<Vec3> w = key_angular_velocities(times, q);
  std::vector<SphericalSegment> seg(n > 0 ? n - 1 : 0);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double h = times[k + 1] - times[k];
    seg[k].a = q[k] * quat_exp(w[k] * (h / 3.0));
    seg[k].b = q[k + 1] * quat_exp(w[k + 1] * (-h / 3.0));
  }
  return seg;
}

Quat spherical_bezier(const Quat& q0, const Quat& a, const Quat& b, const Quat& q1, double u) {
  const Quat p01 = slerp(q0, a, u), p12 = slerp(a, b, u), p23 = slerp(b, q1, u);
  const Quat p012 = slerp(p01, p12, u), p123 = slerp(p12, p23, u);
  return slerp(p012, p123, u);
}

Vec3 exp_map_rate(const Vec3& phi, const Vec3& w) {
  const double t2 = glm::dot(phi, phi);
  const double t = std::sqrt(t2);
  // J_r^-1(phi) = I + phi^/2 + beta phi^2, beta = 1/t^2 - (1 + cos t) / (2 t sin t).
  double beta;
  if (t < 1e-4) {
    beta = 1.0 / 12.0 + t2 / 720.0;
  } else {
    const double s = std::sin(t);
    // Near t = pi the map is singular; cap beta so a half-turn segment stays finite.
    beta = std::fabs(s) < 1e-9 ? 1.0 / t2 : 1.0 / t2 - (1.0 + std::cos(t)) / (2.0 * t * s);
  }
  const Vec3 pw = glm::cross(phi, w);
  return w + 0.5 * pw + beta * glm::cross(phi, pw);
}

std::vector<SphericalCubic> spherical_cubics(std::span<const double> times,
                                             std::span<const Quat> keys, std::vector<Quat>& q) {
  q = align_hemispheres(keys);
  const size_t n = q.size();
  const std::vector<Vec3> w = key_angular_velocities(times, q);
  std::vector<SphericalCubic> seg(n > 0 ? n - 1 : 0);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double h = times[k + 1] - times[k];
    const Vec3 l = quat_log(glm::conjugate(q[k]) * q[k + 1]);
    // Hermite in u: h(0) = 0, h(1) = l, h'(0) = w_k h, h'(1) = J_r^-1(l) w_k+1 h.
    const Vec3 m0 = w[k] * h;
    const Vec3 m1 = exp_map_rate(l, w[k + 1]) * h;
    seg[k].q0 = q[k];
    seg[k].c = m0;
    seg[k].b = 3.0 * l - 2.0 * m0 - m1;
    seg[k].a = -2.0 * l + m0 + m1;
  }
  return seg;
}

}  // namespace shaker
