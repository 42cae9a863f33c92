#include "ik/kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "skeleton/dofs.h"
#include "skeleton/shape.h"

namespace shaker::ik {

namespace {

Mat3 cross_matrix(const Vec3& v) {
  // GLM matrices are column-major: Mat3(col0, col1, col2).
  return Mat3(Vec3(0, v.z, -v.y), Vec3(-v.z, 0, v.x), Vec3(v.y, -v.x, 0));
}

// exp(v) as a quaternion (as quat_exp) and the left Jacobian of the exponential map at v, from
// one sincos of the half angle: FK of a ball joint is otherwise trig-bound.
Quat exp_and_left_jacobian(const Vec3& v, Mat3& jl) {
  const double t2 = glm::dot(v, v), t = std::sqrt(t2);
  if (t < 1e-4) {
    jl = exp_map_left_jacobian(v);
    return quat_exp(v);
  }
  double s, c;
  ::sincos(0.5 * t, &s, &c);
  // 1 - cos t = 2 sin²(t/2), sin t = 2 sin(t/2) cos(t/2).
  const double a = 2.0 * s * s / t2, b = (t - 2.0 * s * c) / (t2 * t);
  const Mat3 k = cross_matrix(v);
  jl = Mat3(1.0) + a * k + b * (k * k);
  const double h = s / t;
  return Quat(c, h * v.x, h * v.y, h * v.z);
}

}  // namespace

Mat3 exp_map_left_jacobian(const Vec3& v) {
  const double t2 = glm::dot(v, v), t = std::sqrt(t2);
  // (1 - cos t)/t^2 and (t - sin t)/t^3 by their Taylor series near zero.
  double a, b;
  if (t < 1e-4) {
    a = 0.5 - t2 / 24.0;
    b = 1.0 / 6.0 - t2 / 120.0;
  } else {
    a = (1.0 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const Mat3 k = cross_matrix(v);
  return Mat3(1.0) + a * k + b * (k * k);
}

Kinematics::Kinematics(const CharacterModel& model)
    : model_(&model), axes_(size_t(model.dof_count())), dofs_(size_t(model.dof_count())) {
  for (int i = 0; i < model.bodypart_count(); ++i) {
    const Bodypart& b = model.bodypart(i);
    tensor_[i] = mass_tensor(b.shape, b.mass);
  }
}

namespace {

// A joint's local rotation and its DOF axes in the parent's frame (a free root's in the world).
Quat local_frame(const Joint& j, const double* d, Vec3* la) {
  switch (j.type) {
    case JointType::kRigidBody: {
      Mat3 jl;
      const Quat q = exp_and_left_jacobian(Vec3(d[3], d[4], d[5]), jl);
      for (int k = 0; k < 3; ++k) la[k] = jl[k];
      return q;
    }
    case JointType::kHinge:
      la[0] = unit_axis(j.axes[0]);
      return axis_angle(la[0], d[0]);
    case JointType::kPivot:
    case JointType::kElbow: {
      const Vec3 a = unit_axis(j.axes[0]), c = unit_axis(j.axes[1]);
      const Quat ra = axis_angle(a, d[0]);
      la[0] = a;
      la[1] = ra * c;
      return ra * axis_angle(c, d[1]);
    }
    case JointType::kBallSocket: {
      // DOFs (twist, sx, sz): q = exp(sx, 0, sz) * R(Y, twist).
      Mat3 jl;
      const Quat swing = exp_and_left_jacobian(Vec3(d[1], 0.0, d[2]), jl);
      la[0] = swing * Vec3(0, 1, 0);
      la[1] = jl[0];
      la[2] = jl[2];
      return swing * axis_angle(Vec3(0, 1, 0), d[0]);
    }
  }
  return Quat(1, 0, 0, 0);
}

}  // namespace

void Kinematics::update(std::span<const double> dofs, bool moments) {
  const CharacterModel& m = *model_;
  const int n = m.bodypart_count();
  // Per bodypart: whether its world frame can differ from the last update's (its DOFs or an
  // ancestor's changed). One that cannot keeps its frame and axes: a solve holding most of the
  // body recomputes only the joints it moves and their descendants.
  bool moved[kMaxBodyparts];
  for (int i = 0; i < n; ++i) {
    const Bodypart& b = m.bodypart(i);
    const int first = m.first_dof(i), count = dof_count(b.joint.type);
    const double* d = dofs.data() + first;
    DofAxis* ax = axes_.data() + first;
    const Vec3* la = local_axes_[i].data();
    // Bitwise: -0 and +0 give differently signed rotations.
    moved[i] = !warm_ || std::memcmp(d, dofs_.data() + first, sizeof(double) * count) != 0;
    if (moved[i]) pose_.rotations[i] = local_frame(b.joint, d, local_axes_[i].data());
    if (b.parent >= 0) moved[i] = moved[i] || moved[b.parent];
    if (!moved[i]) continue;
    const Quat& q = pose_.rotations[i];
    if (b.joint.type == JointType::kRigidBody) {
      pose_.root = Vec3(d[0], d[1], d[2]);
      for (int k = 0; k < 3; ++k) {
        ax[k] = {unit_axis(k), pose_.root, true};
        ax[3 + k] = {la[k], pose_.root, false};
      }
      world_[i] = {pose_.root, q};
      continue;
    }
    const Transform& parent = world_[b.parent];
    const Vec3 o = parent.apply(b.offset);
    for (int k = 0; k < count; ++k) ax[k] = {parent.rotation * la[k], o, false};
    world_[i] = {o, parent.rotation * q};
  }
  std::copy(dofs.begin(), dofs.begin() + m.dof_count(), dofs_.begin());
  warm_ = true;
  if (moments) update_moments();
}

void Kinematics::update_moments() {
  const CharacterModel& m = *model_;
  const int n = m.bodypart_count();
  for (int i = 0; i < n; ++i) {
    const Bodypart& b = m.bodypart(i);
    const Transform& w = world_[i];
    const Mat3 r = glm::mat3_cast(w.rotation);
    const Vec3 p = w.translation;
    const Vec3 mc = r * (b.mass * b.shape.centre);  // first moment about the joint, world axes
    SubtreeMoments& s = subtree_[i];
    s.mass = b.mass;
    s.first = mc + b.mass * p;
    s.second = r * tensor_[i] * glm::transpose(r) + glm::outerProduct(mc, p) +
               glm::outerProduct(p, mc) + b.mass * glm::outerProduct(p, p);
  }
  // Parents precede children, so a reverse sweep accumulates every subtree.
  for (int i = n - 1; i > 0; --i) {
    SubtreeMoments& p = subtree_[m.bodypart(i).parent];
    p.mass += subtree_[i].mass;
    p.first += subtree_[i].first;
    p.second += subtree_[i].second;
  }
}

}  // namespace shaker::ik
