// The actor (thesis 7.1): its static model — a name, a character model, where it starts — kept
// apart from what running its script computes — the actions performed so far, the rough-cut
// into which their motions are assembled, and the final-cut the constraint engine makes of it
// (MuJoCo's mjModel / mjData split). Short named stages go from one to the other:
// action_start (where the next action begins), perform (a motion model executes and its motion
// joins the rough-cut), solve_final_cut (invariants enforced over the whole animation).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "clip/composite.h"
#include "clip/sampled_primitive.h"
#include "ik/constraint_engine.h"
#include "motion/motion_model.h"
#include "motion/style_library.h"

namespace shaker::script {

// One action of a script: a motion model, a style and the parameters set explicitly.
struct Action {
  std::string motion_model;
  std::string style = "default";
  std::vector<motion::ParameterSetting> settings;
  bool operator==(const Action&) const = default;
};

struct ActorModel {
  std::string name = "actor";
  const CharacterModel* character = nullptr;
  motion::ActorFrame start;  // standing here
  std::optional<Pose> pose;  // its world pose at time 0; the rest pose at `start` when empty
};

// A layer's claim on an underlying action's groups over a span of animation time.
struct GroupYield {
  GroupSet groups = kNoGroups;
  TimeInterval span;
};

struct PerformedAction {
  Action action;
  const motion::MotionModelEntry* entry = nullptr;
  motion::PreparedStylePtr style;
  motion::ActionStart start;
  motion::MotionModelOutput output;  // as placed: its motion and key-times in animation time
  std::vector<motion::Pause> pauses;
  TimeInterval interval;  // animation time the action's motion occupies in the rough-cut
  // The span over which its invariants hold: from the start of the transition into it to the
  // start of the transition out of it (its whole interval when it stands alone).
  TimeInterval window;
  // The groups whose invariants it holds: a layered action only its own (thesis 6.2.3.2).
  GroupSet groups = ~GroupSet(0);
  // Spans over which a layer above has taken some of its groups: its invariants on them let go.
  std::vector<GroupYield> yields;
  // Seconds, outside its window, at which its groups are keyed to the rough-cut: where a layer's
  // resumption ends, so what its invariants moved eases back over the resumption.
  std::vector<double> handover_keys;
  // A layered action's place in the script (tweaks attach to it by it): its layer and its place
  // in that layer's stream; unset on level 0 and for holds.
  std::optional<int> layer;
  int stream_index = 0;

  motion::ActionClock clock() const { return {output.key_times, pauses}; }
};

// An invariant's interval in seconds, cut to the action's window and, when its bodypart's group
// is not the action's or is yielded to a layer, around that; nullopt when nothing is left.
std::optional<TimeInterval> active_seconds(const PerformedAction& action,
                                           const motion::ActionInvariant& invariant);

// Whether `bodypart`'s group is not the action's at animation time t: a layered action's other
// groups, or groups it yields to a layer or hold then. Its goals there are not its to meet.
bool gave_away(const PerformedAction& action, int bodypart, double t);

// The action's invariants as the constraint engine takes them, each cut to its window.
std::vector<ik::TimedConstraint> action_constraints(const CharacterModel& model,
                                                    const PerformedAction& action);

struct ActorState {
  std::vector<PerformedAction> actions;  // level 0
  std::vector<PerformedAction> layered;  // above it, in the order the layers were added
  CompositePtr rough_cut;                // the clip-composite of every action's motion (thesis A.8)
};

// Level 0's actions, then the layered ones.
std::vector<const PerformedAction*> all_actions(const ActorState& state);

// The actor's pose at time 0: `pose`, else the rest pose at its start frame.
Pose start_pose(const ActorModel& actor);

// Where the next action begins: at rest at the start frame, or where the last action ends.
motion::ActionStart action_start(const ActorModel& actor, const ActorState& state);
// The actor as `rough_cut` has it at `time`, standing on the start frame's floor.
motion::ActionStart action_start_at(const ActorModel& actor, const Clip& rough_cut, double time);

// Executes the action's motion model from action_start and appends its motion to the rough-cut.
// Throws shaker::Error (motion model or style unknown, every validation finding) and leaves
// `state` unchanged then.
void perform(const ActorModel& actor, ActorState& state, const Action& action,
             motion::StyleLibrary& styles, const motion::WorldView& world);

struct FinalCutOptions {
  double fps = 30.0;
  int threads = 1;
};

struct FinalCut {
  std::shared_ptr<const SampledPrimitive> clip;
  ik::ConstraintEngineResult engine;
  std::vector<ik::TimedConstraint> constraints;  // what was enforced, in seconds
  // The tweaks' time adjustments (tweak_cleanup.h): an action's times (its clock's seconds)
  // into the final-cut's; empty: the same.
  std::function<double(double)> to_final_time;
};

// What the user's tweaks (tweak_cleanup.h) add to the clean-up: the rough-cut under it with
// their warp and time adjustments, their keys and nails beside the invariants (in the
// rough-cut's time), and the time-warp whose forward map takes every constraint's and key's
// time into the final-cut's (thesis 7.4.2.2).
struct CleanupAdditions {
  ClipPtr rough_cut;
  std::vector<ik::TimedConstraint> constraints;
  std::function<double(double)> to_final_time;  // empty: the identity
};

// Every action's invariants through the bridge (motion/invariant.h) and its bracketing keys,
// then the constraint engine over the rough-cut (thesis 7.3.2).
FinalCut solve_final_cut(const ActorModel& actor, const ActorState& state,
                         const FinalCutOptions& options = {},
                         const CleanupAdditions* additions = nullptr);

}  // namespace shaker::script
