#include "core/spherical_curve.h"

namespace shaker {

std::vector<SphericalSegment> spherical_controls(std::span<const double> times,
                                                 std::span<const Quat> keys, std::vector<Quat>& q) {
  const size_t n = keys.size();
  q.assign(keys.begin(), keys.end());
  for (size_t i = 1; i < n; ++i) {
    if (glm::dot(q[i - 1], q[i]) < 0.0) q[i] = -q[i];
  }
  // Body-frame angular velocity at each key from its neighbours (q_i * exp(w dt) ~ q(t_i+dt)).
  std::vector<Vec3> w(n, Vec3(0.0));
  for (size_t i = 1; i + 1 < n; ++i) {
    const Vec3 chord = quat_log(glm::conjugate(q[i - 1]) * q[i + 1]);
    // The chord's rotation expressed in key i's frame.
    const Vec3 in_i = glm::conjugate(glm::conjugate(q[i - 1]) * q[i]) * chord;
    w[i] = in_i / (times[i + 1] - times[i - 1]);
  }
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

}  // namespace shaker
