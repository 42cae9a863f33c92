#include "skeleton/dofs.h"

namespace shaker {

void pose_to_dofs(const CharacterModel& model, const Pose& pose, std::span<double> dofs) {
  for (int i = 0; i < model.bodypart_count(); ++i) {
    const Joint& j = model.bodypart(i).joint;
    double* d = dofs.data() + model.first_dof(i);
    if (j.type == JointType::kRigidBody) {
      d[0] = pose.root.x;
      d[1] = pose.root.y;
      d[2] = pose.root.z;
      d += 3;
    }
    joint_from_quat(j, pose.rotations[i], std::span<double>(d, rotation_dof_count(j.type)));
  }
}

void dofs_to_pose(const CharacterModel& model, std::span<const double> dofs, Pose& pose) {
  for (int i = 0; i < model.bodypart_count(); ++i) {
    const Joint& j = model.bodypart(i).joint;
    const double* d = dofs.data() + model.first_dof(i);
    if (j.type == JointType::kRigidBody) {
      pose.root = Vec3(d[0], d[1], d[2]);
      d += 3;
    }
    pose.rotations[i] = joint_to_quat(j, std::span<const double>(d, rotation_dof_count(j.type)));
  }
}

int clamp_pose(const CharacterModel& model, Pose& pose) {
  int moved = 0;
  for (int i = 0; i < model.bodypart_count(); ++i) {
    const Joint& j = model.bodypart(i).joint;
    if (j.type == JointType::kRigidBody) continue;
    double d[3];
    joint_from_quat(j, pose.rotations[i], d);
    const Quat projected = joint_to_quat(j, d);
    const bool clamped = joint_clamp(j, d);
    if (clamped || angle_between(projected, pose.rotations[i]) > 1e-12) ++moved;
    pose.rotations[i] = joint_to_quat(j, d);
  }
  return moved;
}

bool pose_within_limits(const CharacterModel& model, const Pose& pose, double tolerance) {
  for (int i = 0; i < model.bodypart_count(); ++i) {
    const Joint& j = model.bodypart(i).joint;
    double d[3];
    joint_from_quat(j, pose.rotations[i], d);
    if (!joint_within_limits(j, d, tolerance)) return false;
  }
  return true;
}

}  // namespace shaker
