#include "skeleton/joint.h"

#include <algorithm>
#include <cmath>

#include "skeleton/ball_socket.h"

namespace shaker {

int dof_count(JointType type) {
  switch (type) {
    case JointType::kRigidBody:
      return 6;
    case JointType::kHinge:
      return 1;
    case JointType::kPivot:
      return 2;
    case JointType::kBallSocket:
      return 3;
    case JointType::kElbow:
      return 2;
  }
  return 0;
}

int rotation_dof_count(JointType type) {
  return type == JointType::kRigidBody ? 3 : dof_count(type);
}

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::kRigidBody:
      return "rigid6";
    case JointType::kHinge:
      return "hinge1";
    case JointType::kPivot:
      return "pivot2";
    case JointType::kBallSocket:
      return "ball3";
    case JointType::kElbow:
      return "elbow2";
  }
  return "?";
}

std::string dof_name(const Joint& j, int dof) {
  static const char* const kAxis[] = {"x", "y", "z"};
  switch (j.type) {
    case JointType::kRigidBody: {
      static const char* const kRoot[] = {"tx", "ty", "tz", "rx", "ry", "rz"};
      return kRoot[dof];
    }
    case JointType::kBallSocket: {
      static const char* const kBall[] = {"twist", "sx", "sz"};
      return kBall[dof];
    }
    default:
      return kAxis[j.axes[dof]];
  }
}

Vec3 unit_axis(int axis) {
  Vec3 v(0.0);
  v[axis] = 1.0;
  return v;
}

namespace {

// R(a, alpha) * R(b, beta) for orthogonal axes a, b; decomposed through where q sends b
// (R(b) fixes b) and then where the remainder sends a.
void two_axis_from_quat(int ia, int ib, const Quat& q, double& alpha, double& beta) {
  const Vec3 a = unit_axis(ia), b = unit_axis(ib), c = glm::cross(a, b);
  const Vec3 qb = q * b;
  alpha = std::atan2(glm::dot(qb, c), glm::dot(qb, b));
  const Quat r = axis_angle(a, -alpha) * q;
  const Vec3 ra = r * a;
  beta = std::atan2(-glm::dot(ra, c), glm::dot(ra, a));
}

SwingBounds swing_bounds(const Joint& j) {
  return {j.limits[1].min, j.limits[1].max, j.limits[2].min, j.limits[2].max};
}

}  // namespace

Quat joint_to_quat(const Joint& j, std::span<const double> d) {
  switch (j.type) {
    case JointType::kRigidBody:
      return quat_exp(Vec3(d[0], d[1], d[2]));
    case JointType::kHinge:
      return axis_angle(unit_axis(j.axes[0]), d[0]);
    case JointType::kPivot:
    case JointType::kElbow:
      return axis_angle(unit_axis(j.axes[0]), d[0]) * axis_angle(unit_axis(j.axes[1]), d[1]);
    case JointType::kBallSocket:
      return swing_twist_to_quat({d[0], d[1], d[2]});
  }
  return identity_quat();
}

void joint_from_quat(const Joint& j, const Quat& q_in, std::span<double> d) {
  const Quat q = canonical(glm::normalize(q_in));
  switch (j.type) {
    case JointType::kRigidBody: {
      const Vec3 v = quat_log(q);
      d[0] = v.x;
      d[1] = v.y;
      d[2] = v.z;
      return;
    }
    case JointType::kHinge: {
      // The rotation about the hinge axis that is closest to q (twist about that axis).
      const Vec3 axis = unit_axis(j.axes[0]);
      const double s = glm::dot(Vec3(q.x, q.y, q.z), axis);
      d[0] = 2.0 * std::atan2(s, q.w);
      return;
    }
    case JointType::kPivot:
    case JointType::kElbow:
      two_axis_from_quat(j.axes[0], j.axes[1], q, d[0], d[1]);
      return;
    case JointType::kBallSocket: {
      const SwingTwist st = swing_twist_from_quat(q);
      d[0] = st.twist;
      d[1] = st.sx;
      d[2] = st.sz;
      return;
    }
  }
}

bool joint_within_limits(const Joint& j, std::span<const double> d, double tol) {
  switch (j.type) {
    case JointType::kRigidBody:
      return true;
    case JointType::kBallSocket: {
      const Range& tw = j.limits[0];
      if (d[0] < tw.min - tol || d[0] > tw.max + tol) return false;
      return swing_ellipse_measure(swing_bounds(j), d[1], d[2]) <= 1.0 + tol;
    }
    default: {
      const int n = dof_count(j.type);  // once: the loop test called it every pass
      for (int i = 0; i < n; ++i) {
        if (d[i] < j.limits[i].min - tol || d[i] > j.limits[i].max + tol) return false;
      }
      return true;
    }
  }
}

bool joint_clamp(const Joint& j, std::span<double> d) {
  bool moved = false;
  auto clamp1 = [&](double& v, const Range& r) {
    const double c = std::clamp(v, r.min, r.max);
    moved |= c != v;
    v = c;
  };
  switch (j.type) {
    case JointType::kRigidBody:
      return false;
    case JointType::kBallSocket: {
      clamp1(d[0], j.limits[0]);
      const double sx = d[1], sz = d[2];
      clamp_swing(swing_bounds(j), d[1], d[2]);
      moved |= sx != d[1] || sz != d[2];
      return moved;
    }
    default: {
      const int n = dof_count(j.type);
      for (int i = 0; i < n; ++i) clamp1(d[i], j.limits[i]);
      return moved;
    }
  }
}

Quat joint_clamp_rotation(const Joint& j, const Quat& q) {
  if (j.type == JointType::kRigidBody) return q;
  double d[3];
  joint_from_quat(j, q, d);
  joint_clamp(j, d);
  return joint_to_quat(j, d);
}

}  // namespace shaker
