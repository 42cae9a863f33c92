// What fired triggers do to the physics world at a frame (issue 14): set a body's velocity, push
// it with an impulse, move it kinematically along a path (physics::move_body, at its speed or
// over its duration), a hand's grasp (the body where it is, within kTriggerGraspReach of the
// palm) and release. The script edits are scene_triggers.h's.
#pragma once

#include <span>
#include <vector>

#include "physics/physics_state.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"
#include "scene/trigger_eval.h"

namespace shaker::scene {

inline constexpr double kTriggerGraspReach = 0.15;  // m from the palm to the body's surface

// Each body action of `fired` in order on `world` at its time t (between frames); the grasps
// and releases made are appended to `made`. Throws shaker::Error naming the trigger for an
// action the world refuses (a velocity for a held body, a grasp out of reach).
void apply_body_actions(const SceneModel& scene, const SceneState& state,
                        std::span<const FiredTrigger> fired, double t, physics::PhysicsState& world,
                        std::vector<physics::Connection>& made);

}  // namespace shaker::scene
