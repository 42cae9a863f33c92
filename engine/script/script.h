// The script (thesis 7.1.1.1): what an actor is to perform, as the user wrote it — the static
// half of the director's model/data split. A motion stack with levels and streams; this
// version fills level 0, one stream of segued actions, each flowing into the next through a
// transition. Layering, resumptions and holds (issue 15) add levels and streams beside
// `actions` (docs/architecture.md says how); nothing here changes for them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motion/action_clock.h"
#include "motion/transition_plan.h"
#include "script/actor.h"
#include "script/layer.h"
#include "script/tweak.h"

namespace shaker::script {

// One action of level 0 with what the script says about its transition in.
struct ScriptAction {
  Action action;
  motion::TransitionControls transition;  // into this action
  double exit_offset = 0.0;  // seconds after the predecessor's release-goal the transition begins
  std::vector<motion::Pause> pauses;  // in this action's canonical time
  // Animation seconds before which the action may not begin (a scene's `after`, thesis 7.2.1):
  // until then its predecessor holds at its exit — a pause there — or, for the first action,
  // the action holds its first pose (a pause at canonical 0).
  std::optional<double> not_before;
  // A later action of a layer's stream (ScriptLayer): its own start method on the underlying
  // action's timeline; unset, it segues from the action before it at that one's exit.
  std::optional<LayerStart> layer_start;
  bool operator==(const ScriptAction&) const = default;
};

// A level above 0 (layer.h): how it sits on level 0 and its stream of actions, whose
// positions are in the underlying action's frame at that action's start. The first starts by
// spec.start; each later one segues from the one before it, or starts by its own layer_start —
// when that leaves room, its groups resume the motion beneath in between (6.2.3.3).
struct ScriptLayer {
  LayerSpec spec;
  std::vector<ScriptAction> actions;
  bool operator==(const ScriptLayer&) const = default;
};

struct Script {
  ActorModel actor;
  std::vector<ScriptAction> actions;
  std::vector<ScriptLayer> layers;
  std::vector<HoldSpec> holds;
  std::vector<Tweak> tweaks;  // the user's hand on the result (tweak.h): the clean-up's alone
};

// The script-level parameters of an action, reserved for every motion model (no model may
// declare one: tests/script holds every registered model to it).
inline constexpr const char* kReservedParameters[] = {
    "transition-duration", "transition-geometry", "transition-resolve",
    "enter-offset",        "exit-offset",         "pause",
    "start-position",      "start-facing",
};
bool is_reserved_parameter(std::string_view name);

// Reads one NAME=VALUE of the reserved names into `action` (and, for the first action of the
// chain, the actor's start in `actor`). `index` is the action's place in the script; the start
// of a segued action is its predecessor's, so setting it there is refused naming the first
// action, which owns it (thesis 7.4.1). Throws shaker::Error with the legal values.
void set_script_parameter(ScriptAction& action, int index, const Script& script,
                          std::string_view name, std::string_view value, ActorModel& actor);

}  // namespace shaker::script
