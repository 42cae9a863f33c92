#include "ik/orientation_constraints.h"

#include <cmath>

#include "core/error.h"

namespace shaker::ik {

OrientationConstraint::OrientationConstraint(BodyFrame frame, Quat target, int priority)
    : Constraint(priority), frame_(frame), target_(target) {
  if (!is_finite(target) || std::fabs(glm::length(target) - 1.0) > 1e-6) {
    throw Error("orientation constraint: target is not a unit quaternion");
  }
}

OrientationConstraint::OrientationConstraint(BodyFrame frame, BodyFrame other, Quat offset,
                                             int priority)
    : OrientationConstraint(frame, offset, priority) {
  other_ = other;
}

void OrientationConstraint::evaluate(const EvalContext& ctx, std::span<double> c,
                                     JacobianRows j) const {
  const Kinematics& ka = *ctx.actors[frame_.actor];
  const Quat ra = ka.world(frame_.bodypart).rotation;
  const Quat rt =
      other_ ? ctx.actors[other_->actor]->world(other_->bodypart).rotation * target_ : target_;
  const Quat e = canonical(ra * glm::conjugate(rt));
  const Vec3 v(e.x, e.y, e.z);
  c[0] = v.x;
  c[1] = v.y;
  c[2] = v.z;
  // Turning R_a by w (world): d vec(e) = (w_e w + w × v) / 2; turning the target side by w:
  // d vec(e) = −(w_e w − w × v) / 2.
  Vec3 ang_a[3], ang_b[3];
  for (int i = 0; i < 3; ++i) {
    const Vec3 ei = unit_axis(i), vxe = glm::cross(v, ei);
    ang_a[i] = 0.5 * (e.w * ei + vxe);
    ang_b[i] = -0.5 * (e.w * ei - vxe);
  }
  const Vec3 o = ka.world(frame_.bodypart).translation;
  add_body_jacobian(ctx, frame_.actor, frame_.bodypart, o, nullptr, ang_a, 3, j);
  if (other_) {
    add_body_jacobian(ctx, other_->actor, other_->bodypart, o, nullptr, ang_b, 3, j);
  }
}

double OrientationConstraint::tolerance(double, double angle_tol) const { return 0.5 * angle_tol; }

void OrientationConstraint::validate(std::span<const CharacterModel* const> models) const {
  check_body(models, frame_.actor, frame_.bodypart, "orientation constraint");
  if (other_) check_body(models, other_->actor, other_->bodypart, "orientation constraint");
}

AimConstraint::AimConstraint(ActorPoint origin, Vec3 axis, Vec3 target, int priority)
    : Constraint(priority), origin_(origin), target_(target) {
  if (!is_finite(target)) throw Error("aim constraint: target is not finite");
  init_axis(axis);
}

AimConstraint::AimConstraint(ActorPoint origin, Vec3 axis, ActorPoint target, int priority)
    : Constraint(priority), origin_(origin), target_point_(target) {
  init_axis(axis);
}

AimConstraint::AimConstraint(ActorPoint origin, Vec3 axis, std::function<Vec3(double)> trajectory,
                             int priority)
    : Constraint(priority), origin_(origin), trajectory_(std::move(trajectory)) {
  if (!trajectory_) throw Error("aim constraint: empty trajectory");
  init_axis(axis);
}

void AimConstraint::init_axis(Vec3 axis) {
  const double len = glm::length(axis);
  if (!(len > 1e-12) || !std::isfinite(len)) throw Error("aim constraint: axis must be non-zero");
  axis_ = axis / len;
  // Any two unit vectors completing an orthonormal frame with the axis.
  const Vec3 helper = std::fabs(axis_.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  b1_ = glm::normalize(glm::cross(axis_, helper));
  b2_ = glm::cross(axis_, b1_);
}

void AimConstraint::evaluate(const EvalContext& ctx, std::span<double> c, JacobianRows j) const {
  const Kinematics& k = *ctx.actors[origin_.actor];
  const Transform& w = k.world(origin_.bodypart);
  const Vec3 x = w.apply(origin_.local);
  const Vec3 t = target_point_ ? ctx.actors[target_point_->actor]->point(target_point_->bodypart,
                                                                         target_point_->local)
                 : trajectory_ ? trajectory_(ctx.time)
                               : target_;
  const Vec3 dl = glm::conjugate(w.rotation) * (t - x);
  const double len = glm::length(dl);
  if (!(len > 1e-9)) throw Error("aim constraint: the target coincides with the aiming point");
  const Vec3 u = dl / len;
  c[0] = glm::dot(b1_, u);
  c[1] = glm::dot(b2_, u);
  // dC_i = g_i · d(dl) with g_i = (b_i − u (u · b_i)) / |dl|; turning the bodypart's chain by w
  // about o gives d(dl) = −R^T (w × (t − o)), moving the target gives d(dl) = R^T dt.
  Vec3 lin_body[2], lin_target[2];
  const Vec3 b[2] = {b1_, b2_};
  for (int i = 0; i < 2; ++i) {
    const Vec3 g = (b[i] - u * glm::dot(u, b[i])) / len;
    lin_target[i] = w.rotation * g;
    lin_body[i] = -lin_target[i];
  }
  add_body_jacobian(ctx, origin_.actor, origin_.bodypart, t, lin_body, nullptr, 2, j);
  if (target_point_) {
    add_body_jacobian(ctx, target_point_->actor, target_point_->bodypart, t, lin_target, nullptr, 2,
                      j);
  }
}

void AimConstraint::validate(std::span<const CharacterModel* const> models) const {
  check_body(models, origin_.actor, origin_.bodypart, "aim constraint");
  if (target_point_)
    check_body(models, target_point_->actor, target_point_->bodypart, "aim constraint");
}

}  // namespace shaker::ik
