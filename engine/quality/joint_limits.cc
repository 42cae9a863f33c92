// Joint-limit violations: bodypart-frames whose rotation the joint cannot reach within its limits.
#include "quality/measures.h"

namespace shaker::quality {

int limit_violations(const MotionFrames& motion) {
  const CharacterModel& model = *motion.model;
  int count = 0;
  for (const Pose& pose : motion.poses) {
    for (int b = 0; b < model.bodypart_count(); ++b) {
      const Joint& joint = model.bodypart(b).joint;
      if (joint.type == JointType::kRigidBody) continue;  // the root has no limits
      // The rotation clamped by the joint (projected onto its own DOFs, so a knee bent sideways
      // counts too, then clamped to its limits) is more than the tolerance away.
      const Quat& q = pose.rotations[b];
      if (angle_between(q, joint_clamp_rotation(joint, q)) > kLimitTolerance) ++count;
    }
  }
  return count;
}

}  // namespace shaker::quality
