// A scene's triggers run over its directed final-cuts with no physics (issue 14, until the
// Bullet loop drives them): each frame's facts are its time, the key-times its actions reach
// and where the entities the conditions name are — an actor's bodyparts as its final-cut puts
// them, bodies where the simulation put them (state.bodies) else where declared, props where
// the scene declares them — with no contacts. What fires
// is carried out by apply_trigger_actions (scene_triggers.h). The sandbox loop
// (sandbox_loop.h) adds the simulation's contacts and failures to the same FrameFacts.
#pragma once

#include <vector>

#include "scene/scene_triggers.h"

namespace shaker::scene {

// The facts of the frame ending at `t`, `dt` after the previous one (speeds are backward
// differences over dt): time, key-times reached in (t - dt, t], and every entity the triggers'
// region and rest conditions name.
FrameFacts kinematic_facts(const SceneModel& scene, const SceneState& state, double t, double dt);

struct TriggerLog {
  std::vector<FiredTrigger> fired;      // in time order
  std::vector<ScriptEditRecord> edits;  // the re-syntheses, in time order
};

// Every frame of options.fps from 0 to the scene's end (which edits may move): facts, triggers,
// their script edits. Throws what apply_trigger_actions throws.
TriggerLog run_triggers(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                        const script::DirectorOptions& options);

}  // namespace shaker::scene
