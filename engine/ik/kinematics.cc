#include "ik/kinematics.h"

#include <algorithm>
#include <cmath>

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

void Kinematics::update(std::span<const double> dofs, bool moments) {
  const CharacterModel& m = *model_;
  const int n = m.bodypart_count();
  std::copy(dofs.begin(), dofs.begin() + m.dof_count(), dofs_.begin());
  for (int i = 0; i < n; ++i) {
    const Bodypart& b = m.bodypart(i);
    const double* d = dofs.data() + m.first_dof(i);
    DofAxis* ax = axes_.data() + m.first_dof(i);
    const Joint& j = b.joint;
    Quat q;
    if (j.type == JointType::kRigidBody) {
      const Vec3 v(d[3], d[4], d[5]);
      pose_.root = Vec3(d[0], d[1], d[2]);
      Mat3 jl;
      q = exp_and_left_jacobian(v, jl);
      for (int k = 0; k < 3; ++k) {
        ax[k] = {unit_axis(k), pose_.root, true};
        ax[3 + k] = {jl[k], pose_.root, false};
      }
      world_[i] = {pose_.root, q};
    } else {
      const Transform& parent = world_[b.parent];
      const Vec3 o = parent.apply(b.offset);
      switch (j.type) {
        case JointType::kHinge: {
          const Vec3 a = unit_axis(j.axes[0]);
          q = axis_angle(a, d[0]);
          ax[0] = {parent.rotation * a, o, false};
          break;
        }
        case JointType::kPivot:
        case JointType::kElbow: {
          const Vec3 a = unit_axis(j.axes[0]), c = unit_axis(j.axes[1]);
          const Quat ra = axis_angle(a, d[0]);
          q = ra * axis_angle(c, d[1]);
          ax[0] = {parent.rotation * a, o, false};
          ax[1] = {parent.rotation * (ra * c), o, false};
          break;
        }
        case JointType::kBallSocket: {
          // DOFs (twist, sx, sz): q = exp(sx, 0, sz) * R(Y, twist).
          const Vec3 s(d[1], 0.0, d[2]);
          Mat3 jl;
          const Quat swing = exp_and_left_jacobian(s, jl);
          q = swing * axis_angle(Vec3(0, 1, 0), d[0]);
          ax[0] = {parent.rotation * (swing * Vec3(0, 1, 0)), o, false};
          ax[1] = {parent.rotation * jl[0], o, false};
          ax[2] = {parent.rotation * jl[2], o, false};
          break;
        }
        case JointType::kRigidBody:
          break;
      }
      world_[i] = {o, parent.rotation * q};
    }
    pose_.rotations[i] = q;
  }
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
