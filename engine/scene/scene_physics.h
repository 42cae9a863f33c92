// The physics half of running a scene (issue 14): the scene's physics model — its rigid bodies
// and props in entity order, every actor's bodyparts as kinematic proxies — and a directed scene
// simulated frame by frame, each actor's final-cut (its own interpolation, at every substep's
// time) driving its proxies.
#pragma once

#include <vector>

#include "physics/body_trajectory.h"
#include "physics/physics_model.h"
#include "physics/physics_state.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::scene {

physics::PhysicsModel physics_model(const SceneModel& scene);

// Every actor's bodypart frames at t, as scene_world.h's actor_pose and forward kinematics give
// them (actors in the scene's script order, as physics_model lists them).
physics::ProxyDrive final_cut_drive(const SceneModel& scene, const SceneState& state);

struct SceneSimulation {
  std::vector<physics::BodyTrajectory> bodies;  // per rigid body, frame k at k / fps
  std::vector<physics::ContactEvent> events;    // in time order
  long steps = 0;
  int frames = 0;  // frames simulated beyond frame 0
};

// From t = 0 to scene_end, a frame at a time (the state directed: run_scene before), making the
// grasps and releases of `connections` at their substeps.
SceneSimulation simulate_scene(const SceneModel& scene, const SceneState& state,
                               std::span<const physics::Connection> connections = {});

// The stage after run_scene: a scene with rigid bodies simulated with the connections its actions
// plan (scene_connections.h), into state.bodies; without bodies, nothing.
void simulate_bodies(const SceneModel& scene, SceneState& state);

}  // namespace shaker::scene
