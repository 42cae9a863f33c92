// Every body's pose and velocity frame by frame, recorded as the world runs, so that the scene
// can ask where a body was at a past time t (scene::SceneWorld::rigid_body).
#pragma once

#include <string>
#include <vector>

#include "physics/physics_state.h"

namespace shaker::physics {

struct BodyTrajectory {
  std::string name;
  double fps = 30.0;
  std::vector<BodyState> frames;  // frame k at t = k / fps

  // Between frames: positions and velocities linear, rotations slerped; held at both ends.
  // Throws when nothing was recorded.
  BodyState at(double t) const;
};

// One trajectory per body, each holding the state now as its frame 0.
std::vector<BodyTrajectory> start_trajectories(const PhysicsState& state, double fps);
// Appends every body's state now (call after each advance_frame).
void record_frame(const PhysicsState& state, std::vector<BodyTrajectory>& trajectories);

}  // namespace shaker::physics
