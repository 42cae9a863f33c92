// The sandbox's figures of one actor (issue 14; docs/metrics.md "Sandbox"), read from a run's
// world (state.bodies): the contacts its bodyparts began, the grasps it made, each throw's error
// against its target and the hits it took from bodies.
#pragma once

#include <optional>
#include <vector>

#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::scene {

// A body that touches a bodypart moving at this speed or more hit it (a hand reaching a resting
// ball is not hit by it).
inline constexpr double kHitSpeed = 0.5;  // m/s

struct ThrowFigures {
  std::string id;                         // the throwing action's
  std::optional<double> target_error_mm;  // null: the body never left the hand
};

struct SandboxFigures {
  int contacts = 0;  // contact-begins naming one of its bodyparts
  int grasps = 0;    // grasps it made
  std::vector<ThrowFigures> throws;
  int hits = 0;  // contact-begins of a body coming at kHitSpeed or more against its bodyparts
};

// Throws shaker::Error for a state that was not simulated.
SandboxFigures sandbox_figures(const SceneModel& scene, const SceneState& state, int actor);

// Its keys as metrics.json appends them to the actor's object: `"contacts": 2, ...`.
std::string sandbox_json(const SandboxFigures& f);

}  // namespace shaker::scene
