// The director (thesis 3.5 steps 0-3, 7.1): turns a script into an actor's final-cut through
// short named stages, each testable alone, in the way MuJoCo steps mjModel into mjData:
//   clear            step 0: forget what the last run computed (the cache of executions stays);
//   execute_action   step 1: one action's motion model, from where its predecessor's
//                    release-goal leaves the actor (cached: an action whose inputs — its
//                    settings, style, start pose and time — are unchanged is not re-executed);
//   place_action     step 2: its timing (the transition's duration, the prototype transition
//                    retimed to it, the script's pauses), the clip-transition from its
//                    predecessor, and its segments in the rough-cut;
//   solve            step 3: every action's invariants and bracketing keys, each cut to the span
//                    its action holds, through the constraint engine to the final-cut.
// `direct` runs them in order. A changed parameter re-executes that action and those after it
// whose start it moves; a changed invariant value (set_invariant_point) or a tweak-only edit
// (script.tweaks, tweak.h) re-runs only `solve`.
// The script (script.h) is the static model; DirectorState is what running it computes.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "script/script.h"

namespace shaker::script {

// What the director chose for the transition into an action.
struct TransitionRecord {
  TimeInterval interval;  // animation time
  motion::TransitionMethods methods;
  motion::TransitionTiming timing;
  std::array<TransitionShape, kMaxGroups> shapes{};
  ClipPtr clip;
  double peak_speed_ratio = 0.0;  // the largest group mass speed over its limit, as sampled
  // The successor's footsteps before its achieve-goal (the stance analyser's, or its own) at
  // their own pace: the transition lasts at least until the last of them strikes.
  double steps_seconds = 0.0;
};

// One action's execution, kept for the next run.
struct Execution {
  ScriptAction action;
  motion::ActionStart start;
  motion::PreparedStylePtr style;
  const motion::MotionModelEntry* entry = nullptr;
  motion::MotionModelOutput output;            // as the model gave it, before placement
  std::optional<double> successor_not_before;  // what its placement waited for
  std::optional<double> goal_time;             // what its moving targets were read at
};

struct DirectorStats {
  int executed = 0;  // motion models run
  int placed = 0;    // actions placed into the rough-cut
  int solved = 0;    // constraint-engine runs
};

struct DirectorOptions {
  double fps = 30.0;
  int threads = 1;
};

// The final-cut a re-synthesis from `from` froze the frames before (script/resynthesis.h):
// actions beginning at or after `from` (and before the next re-synthesis) start from the actor
// as this clip has it, not as the rough-cut does, and their transitions leave from it.
struct FrozenPrefix {
  std::shared_ptr<const SampledPrimitive> clip;
  double from = 0.0;
};

// The prefix an action beginning at `t` starts from: the last whose `from` is at or before t.
const FrozenPrefix* frozen_at(const std::vector<FrozenPrefix>& frozen, double t);

struct DirectorState {
  ActorState performance;  // the actions as placed, and the rough-cut
  std::vector<std::optional<TransitionRecord>> transitions;  // per action: the one into it
  std::vector<Execution> executions;                         // the cache, per action
  // Per action, when its goal is due as last placed: an action aiming at another actor's
  // handle is executed again until it reads the handle at the time it reaches it.
  std::vector<std::optional<double>> goal_times;
  std::vector<PlacedLayer>
      layers;                      // per layered action, as performance.layered (layer_placement.h)
  std::vector<PlacedLayer> holds;  // per script hold (hold_placement.h)
  std::optional<FinalCut> final_cut;
  std::vector<FrozenPrefix> frozen;  // one per re-synthesis, by `from`
  std::vector<Tweak> tweaked;        // the tweaks the final-cut was solved with
  // What the layers and holds were last placed from: the same again over an unchanged level 0,
  // they are not placed again (a tweak-only edit of a layered script runs no motion model).
  std::vector<ScriptLayer> placed_layers;
  std::vector<HoldSpec> placed_holds;
  DirectorStats stats;  // what the last direct() ran
};

void clear(DirectorState& state);
void execute_action(const Script& script, int index, motion::StyleLibrary& styles,
                    const motion::WorldView& world, const DirectorOptions& options,
                    DirectorState& state);
void place_action(const Script& script, int index, const DirectorOptions& options,
                  DirectorState& state);
void solve(const Script& script, const DirectorOptions& options, DirectorState& state);

// Steps 1-2 over the whole script (direct's, before `solve`): true when some action was placed
// anew. Throws as direct does.
bool place_script(const Script& script, motion::StyleLibrary& styles,
                  const motion::WorldView& world, DirectorState& state,
                  const DirectorOptions& options = {});

// Steps 0-3 over the whole script. Throws shaker::Error naming the action (its index from 1
// and its motion model) for any failure, and leaves no final-cut then.
void direct(const Script& script, motion::StyleLibrary& styles, const motion::WorldView& world,
            DirectorState& state, const DirectorOptions& options = {});

// A new value for an invariant of a placed action (a nail's point): the cheap path — the next
// direct() runs only the clean-up. Throws for an action or invariant that does not exist.
void set_invariant_point(DirectorState& state, int index, std::string_view invariant,
                         const Vec3& point);

// The canonical time named by the style's transition block, else by the model's key-time name.
double entry_canonical(const PerformedAction& action, const std::optional<double>& style_time,
                       const std::string& key_time);

// Where the transition out of a placed action begins (its exit, or release-goal, plus the
// successor's exit offset), on a frame.
double transition_start(const PerformedAction& predecessor, double exit_offset, double fps);

}  // namespace shaker::script
