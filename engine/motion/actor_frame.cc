#include "motion/actor_frame.h"

#include <cmath>

namespace shaker::motion {

double heading(const Quat& root_rotation) {
  const Vec3 f = root_rotation * Vec3(0.0, 0.0, 1.0);
  if (std::abs(f.x) < 1e-12 && std::abs(f.z) < 1e-12) return 0.0;
  return std::atan2(f.x, f.z);
}

ActorFrame frame_of_pose(const Pose& pose, double floor_height) {
  return {{pose.root.x, floor_height, pose.root.z}, heading(pose.rotations[0])};
}

}  // namespace shaker::motion
