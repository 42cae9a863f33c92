// The connections (thesis 7.2.2) a directed scene's actions plan for the physics world: a throw
// with an `object` holds it from its start, the palm's frame carrying it, and lets it go at its
// release key-time (motion::ReleasePlan) with the hand's velocity; a catch takes its object at
// its grasp key-time (motion::GraspPlan). Times are animation seconds, read from each action's
// key-times as placed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "physics/physics_state.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::scene {

// In time order (a release before a grasp at the same time: a hand-over).
std::vector<physics::Connection> planned_connections(const SceneModel& scene,
                                                     const SceneState& state);

// One grasp or release line of DIR/events.jsonl (docs/events.md), e.g. {"t": 0.8333, "type":
// "release", "body": "ball", "actor": "hero", "bodypart": "R_Hand"}; `all` the connections made
// in time order, `c` one of them (a release names the holder of the grasp before it in `all`).
std::string connection_line(const physics::Connection& c,
                            const std::vector<physics::Connection>& all);

// When the last planned flight lands (release time plus its flight time), if any action plans
// one: the scene runs on until then, so what is thrown is seen to arrive.
std::optional<double> last_landing(const SceneState& state);

}  // namespace shaker::scene
