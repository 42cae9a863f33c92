// What a throw or a catch promises the simulation loop beyond its motion: when and where a hand
// lets go of a held body and with what velocity (the physics loop releases the body there), and
// when and where a hand takes one. Times are seconds of animation time, points world.
#pragma once

#include <string>

#include "core/math.h"

namespace shaker::motion {

struct ReleasePlan {
  std::string key_time = "release";  // the action's key-time at which the hand lets go
  double time = 0.0;
  std::string hand;          // the handle the body is held at ("R_Hand.palm")
  std::string object;        // the rigid body thrown; "" when the action names none
  Vec3 position{0.0};        // the handle at `time`
  Vec3 velocity{0.0};        // m/s, the handle's at `time`: the body leaves with it
  Vec3 target{0.0};          // where the ballistic flight from `position` lands
  double flight_time = 0.0;  // s, release to target
};

struct GraspPlan {
  std::string key_time = "grasp";  // the action's key-time at which the hand takes the body
  double time = 0.0;
  std::string hand;    // the handle that holds it
  std::string object;  // the rigid body caught
  Vec3 position{0.0};  // where the body is predicted to be at `time`, and the handle is
};

}  // namespace shaker::motion
