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

// DIR/events.jsonl (docs/events.md): the contact events and the connections made, one JSON object
// a line in time order (a connection before the contacts of its time), e.g. {"t": 0.8333, "type":
// "release", "body": "ball", "actor": "hero", "bodypart": "R_Hand"}.
std::string events_jsonl(const SceneBodies& bodies);

// When the last planned flight lands (release time plus its flight time), if any action plans
// one: the scene runs on until then, so what is thrown is seen to arrive.
std::optional<double> last_landing(const SceneState& state);

}  // namespace shaker::scene
