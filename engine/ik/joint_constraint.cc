#include "ik/joint_constraint.h"

#include <cmath>

#include "core/error.h"

namespace shaker::ik {

JointValueConstraint::JointValueConstraint(int actor, int dof, double value, int priority)
    : Constraint(priority), actor_(actor), first_(dof), count_(1) {
  if (!std::isfinite(value)) throw Error("joint value constraint: value is not finite");
  value_[0] = value;
}

JointValueConstraint::JointValueConstraint(const CharacterModel& model, int actor, int bodypart,
                                           const Quat& rotation, int priority)
    : Constraint(priority), actor_(actor), model_(&model) {
  if (bodypart < 0 || bodypart >= model.bodypart_count()) {
    throw Error("joint value constraint: bodypart " + std::to_string(bodypart) +
                " is out of range");
  }
  if (!is_finite(rotation) || std::fabs(glm::length(rotation) - 1.0) > 1e-6) {
    throw Error("joint value constraint: rotation is not a unit quaternion");
  }
  const Joint& joint = model.bodypart(bodypart).joint;
  count_ = rotation_dof_count(joint.type);
  first_ = model.first_dof(bodypart) + (joint.type == JointType::kRigidBody ? 3 : 0);
  joint_from_quat(joint, rotation, std::span<double>(value_.data(), count_));
}

void JointValueConstraint::evaluate(const EvalContext& ctx, std::span<double> c,
                                    JacobianRows j) const {
  const int* col = ctx.columns[actor_];
  const Kinematics& k = *ctx.actors[actor_];
  for (int i = 0; i < count_; ++i) {
    const int d = first_ + i;
    c[i] = k.dof(d) - value_[i];
    if (col[d] >= 0 && j.wanted()) j.row(i)[col[d]] += 1.0;
  }
}

void JointValueConstraint::validate(std::span<const CharacterModel* const> models) const {
  check_body(models, actor_, 0, "joint value constraint");
  const CharacterModel& m = *models[actor_];
  if (model_ && model_ != &m) {
    throw Error("joint value constraint: built for '" + model_->class_name() + "' but actor " +
                std::to_string(actor_) + " is '" + m.class_name() + "'");
  }
  if (first_ < 0 || first_ + count_ > m.dof_count()) {
    throw Error("joint value constraint: DOF " + std::to_string(first_) + " is out of range (" +
                std::to_string(m.dof_count()) + " DOFs)");
  }
}

}  // namespace shaker::ik
