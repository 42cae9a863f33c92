// The actor's frame (thesis 5.3.1: an action is authored, and its parameters are given, relative
// to the actor): origin on the floor under the root, +Y up, facing +Z rotated by `facing`
// about +Y. Style files and `shaker act` write targets in this frame; the rough-cut is in the
// world.
#pragma once

#include "core/math.h"
#include "skeleton/character_model.h"

namespace shaker::motion {

struct ActorFrame {
  Vec3 origin{0.0};     // on the floor (y = 0 for a flat floor)
  double facing = 0.0;  // radians about +Y; 0 faces +Z, pi/2 faces +X

  Quat rotation() const { return axis_angle({0.0, 1.0, 0.0}, facing); }
  Vec3 to_world(const Vec3& local) const { return origin + rotation() * local; }
  Vec3 to_local(const Vec3& world) const { return glm::inverse(rotation()) * (world - origin); }
  Vec3 direction_to_world(const Vec3& d) const { return rotation() * d; }
};

// The heading of a root rotation: the yaw of its +Z axis projected onto the floor (0 when the
// axis is vertical).
double heading(const Quat& root_rotation);

// The frame of a pose: the root projected onto the floor (y = floor_height), its heading.
ActorFrame frame_of_pose(const Pose& pose, double floor_height = 0.0);

}  // namespace shaker::motion
