// Triggers in a running scene (issue 14): what the frames of a directed scene tell the triggers
// without physics (the key-times each action reaches), and the stage that carries out what
// fired — each script edit made at t on the actor's script in the SceneState and the actor
// re-synthesised from t (script/resynthesis.h: its frames before t stay as they were). The body
// actions (grasp, release, velocities, impulses, moving props) are the physics loop's; this
// stage leaves them to it.
#pragma once

#include <span>
#include <vector>

#include "motion/style_library.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"
#include "scene/trigger_eval.h"

namespace shaker::scene {

// The key-times every directed actor's actions reach in (after, upto] seconds, in actor then
// action then key-time order: FrameFacts::key_times for the frame ending at `upto`. A key-time
// after its action's window (cut by the transition out or an interrupt) is never reached.
std::vector<KeyTimeFact> key_time_facts(const SceneModel& scene, const SceneState& state,
                                        double after, double upto);

// One re-synthesis made: which actor, from when, and why; the actions of the edited script
// that could not meet their goals (script::ActionFailure), each stood in for (kFailedStandIn)
// and heard by the triggers when its stand-in begins, or on the next frame if that is t.
struct ScriptEditRecord {
  int actor = 0;  // script index
  double from = 0.0;
  std::string trigger;
  TriggerActionKind kind = TriggerActionKind::kStartAction;
  std::vector<FailureRecord> failures;
};

// The script edits of `fired` (start-action, set-parameter), in order, each on the actor's
// script as it stands and followed by that actor's re-synthesis from t (on a frame of
// options.fps). Other actors are not re-directed, even those that read an edited one. An
// action that fails its goal in the world is stood in for (ScriptEditRecord::failures). Throws
// shaker::Error naming the trigger for an edit that cannot be made (a parameter of an action
// that has begun by t, an interrupt before the current action has begun) or a re-synthesis
// that fails otherwise; the actors re-synthesised before it keep their new state.
std::vector<ScriptEditRecord> apply_trigger_actions(const SceneModel& scene,
                                                    std::span<const FiredTrigger> fired, double t,
                                                    motion::StyleLibrary& styles, SceneState& state,
                                                    const script::DirectorOptions& options);

}  // namespace shaker::scene
