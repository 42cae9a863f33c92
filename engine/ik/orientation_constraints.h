// Orientation constraints of thesis 4.3.6.6: a bodypart's world orientation to a quaternion or to
// another bodypart's (times a fixed offset), and aim-at: a bodypart axis through a body point
// pointing at a world point or at a handle (gaze).
#pragma once

#include <functional>
#include <optional>

#include "ik/constraint.h"

namespace shaker::ik {

struct BodyFrame {
  int actor = 0;
  int bodypart = 0;
};

// C = vector part of the error quaternion R_a · conj(R_target) (w >= 0), 3 rows; each row is
// sin(angle / 2) times an axis component, so the tolerance is half the angle tolerance.
class OrientationConstraint final : public Constraint {
 public:
  OrientationConstraint(BodyFrame frame, Quat target, int priority = 0);
  // R_target = R_other · offset.
  OrientationConstraint(BodyFrame frame, BodyFrame other, Quat offset, int priority = 0);

  int rows() const override { return 3; }
  std::string describe() const override { return "orientation"; }
  void evaluate(const EvalContext& ctx, std::span<double> c, JacobianRows j) const override;
  double tolerance(double position_tol, double angle_tol) const override;
  void validate(std::span<const CharacterModel* const> models) const override;

 private:
  BodyFrame frame_;
  Quat target_;
  std::optional<BodyFrame> other_;
};

// The bodypart's unit `axis` (its own frame), from `origin` (a point in its frame), points at
// the target. With u the unit direction to the target in the bodypart's frame and b1, b2 two
// unit vectors perpendicular to `axis`, C = (b1 · u, b2 · u): 2 rows, each the sine of the
// aiming error about one axis. (It is also zero when the axis points directly away; solves
// start from poses facing their targets.)
class AimConstraint final : public Constraint {
 public:
  AimConstraint(ActorPoint origin, Vec3 axis, Vec3 target, int priority = 0);
  AimConstraint(ActorPoint origin, Vec3 axis, ActorPoint target, int priority = 0);
  // A moving target: `trajectory(t)` at the solve's time (a point to follow that the solve must
  // not move, such as a hand the eyes watch).
  AimConstraint(ActorPoint origin, Vec3 axis, std::function<Vec3(double)> trajectory,
                int priority = 0);

  int rows() const override { return 2; }
  std::string describe() const override { return "aim"; }
  void evaluate(const EvalContext& ctx, std::span<double> c, JacobianRows j) const override;
  double tolerance(double, double angle_tol) const override { return angle_tol; }
  void validate(std::span<const CharacterModel* const> models) const override;

 private:
  void init_axis(Vec3 axis);

  ActorPoint origin_;
  Vec3 axis_, b1_, b2_;
  Vec3 target_{0.0};
  std::optional<ActorPoint> target_point_;
  std::function<Vec3(double)> trajectory_;
};

}  // namespace shaker::ik
