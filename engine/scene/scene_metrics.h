// The figures of a run scene (docs/scene-format.md, "metrics.json"): per actor the quality
// metrics of its final-cut (docs/metrics.md), per action its span and its goals' worst errors
// with their tolerances, per pair of actors how close their bodies came and how deep they
// interpenetrated (quality/pairs.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quality/metrics.h"
#include "quality/pairs.h"
#include "scene/sandbox_metrics.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::scene {

struct ActionFigures {
  std::string id, model, style;
  // Its window, from the transition into it to the one out, in the final-cut's time.
  double start_s = 0.0, end_s = 0.0;
  std::optional<double> goal_error_mm, goal_error_deg;
  std::optional<double> goal_tolerance_mm, goal_tolerance_deg;
};

struct ActorFigures {
  std::string name;
  quality::Metrics metrics;
  std::vector<ActionFigures> actions;
  std::optional<SandboxFigures> sandbox;  // a simulated scene's (sandbox_metrics.h)
};

struct PairFigures {
  std::string a, b;
  quality::PairMeasures measures;
};

struct SceneFigures {
  std::string scene;
  double fps = 30.0;
  std::vector<std::string> overrides;  // as given on the command line
  std::vector<ActorFigures> actors;
  std::vector<PairFigures> pairs;
};

// One directed actor's figures; `ids` name its actions (action-N past their end); `motion`,
// when given, receives its final-cut's frames. Throws shaker::Error for an undirected actor.
ActorFigures measure_actor(const script::Script& script, const script::DirectorState& director,
                           const std::vector<std::string>& ids,
                           quality::MotionFrames* motion = nullptr);

// Throws shaker::Error for a state whose actors have not all been directed.
SceneFigures measure_scene(const SceneModel& scene, const SceneState& state,
                           const std::vector<std::string>& overrides);

// metrics.json: the same bytes for the same figures (four decimals, null where absent).
std::string scene_metrics_json(const SceneFigures& f);

}  // namespace shaker::scene
