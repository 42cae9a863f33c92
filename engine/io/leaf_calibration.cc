#include "io/leaf_calibration.h"

#include <algorithm>
#include <array>

namespace shaker {

namespace {

// A motion clamped before (our own files) lies on its limits, not beyond them.
constexpr double kSlack = 0.5 * kDegToRad;

double at_fraction(std::vector<double> v, double fraction) {
  const size_t k = std::min(v.size() - 1, size_t(fraction * double(v.size())));
  std::nth_element(v.begin(), v.begin() + ptrdiff_t(k), v.end());
  return v[k];
}

// The shift of one DOF nearest 0 that puts [low, high] (its 5th and 95th percentiles) within
// the range, or the one centring them on it when they do not fit.
double dof_shift(double low, double high, const Range& r) {
  if (high - low > r.max - r.min) return 0.5 * (r.min + r.max) - 0.5 * (low + high);
  const double up = r.min - low, down = r.max - high;  // shifts in [up, down] fit
  if (up <= 0.0 && down >= 0.0) return 0.0;
  return std::abs(up) < std::abs(down) ? up : down;
}

}  // namespace

Quat leaf_calibration(const Joint& joint, const std::vector<Quat>& relative) {
  const int n = rotation_dof_count(joint.type);
  if (relative.empty() || joint.type == JointType::kRigidBody) return identity_quat();
  std::array<std::vector<double>, 3> dofs;
  size_t beyond = 0;
  for (const Quat& q : relative) {
    double d[3] = {0.0, 0.0, 0.0};
    joint_from_quat(joint, q, d);
    for (int k = 0; k < n; ++k) dofs[k].push_back(d[k]);
    beyond += !joint_within_limits(joint, std::span<const double>(d, n), kSlack);
  }
  if (2 * beyond <= relative.size()) return identity_quat();
  double median[3] = {0.0, 0.0, 0.0}, shifted[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < n; ++k) {
    median[k] = at_fraction(dofs[k], 0.5);
    shifted[k] = median[k] +
                 dof_shift(at_fraction(dofs[k], 0.05), at_fraction(dofs[k], 0.95), joint.limits[k]);
  }
  return glm::normalize(glm::inverse(joint_to_quat(joint, std::span<const double>(median, n))) *
                        joint_to_quat(joint, std::span<const double>(shifted, n)));
}

}  // namespace shaker
