// Joint-value constraints of thesis 4.3.6.6, for keyframe tweaks: one native DOF to a value, or
// every rotational DOF of a joint to those of a quaternion (C = q_dofs − target_dofs).
#pragma once

#include <array>

#include "ik/constraint.h"

namespace shaker::ik {

class JointValueConstraint final : public Constraint {
 public:
  // DOF `dof` (index into the actor's native DOF vector) to `value` (radians or metres).
  JointValueConstraint(int actor, int dof, double value, int priority = 0);
  // Every rotational DOF of `bodypart`'s joint to the native DOFs of `rotation`; the joint's
  // type is read from `model` to size the constraint.
  JointValueConstraint(const CharacterModel& model, int actor, int bodypart, const Quat& rotation,
                       int priority = 0);

  int rows() const override { return count_; }
  std::string describe() const override { return "joint value"; }
  void evaluate(const EvalContext& ctx, std::span<double> c, JacobianRows j) const override;
  double tolerance(double, double angle_tol) const override { return angle_tol; }
  void validate(std::span<const CharacterModel* const> models) const override;

 private:
  int actor_, first_, count_;
  std::array<double, 3> value_{};
  const CharacterModel* model_ = nullptr;  // set for the whole-joint form
};

}  // namespace shaker::ik
