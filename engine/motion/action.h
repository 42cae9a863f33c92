// What a motion model takes and gives (thesis 5.2, 5.3.1), shaped like an ozz-animation job:
// const inputs — character model, style, parameter settings, the actor's starting state, a
// read-only view of the world — and explicit outputs: a clip expression, invariants over
// canonical-time intervals, bracketing keys, key-times in seconds, and each goal with the
// tolerance the quality metrics check it against. Nothing here assumes one action per actor:
// the start is wherever the actor's previous action left it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "clip/clip.h"
#include "motion/actor_frame.h"
#include "motion/hand_plans.h"
#include "motion/invariant.h"
#include "motion/parameter.h"
#include "motion/prepared_style.h"
#include "motion/world_view.h"

namespace shaker::motion {

// A value the user set explicitly (free parameters are not listed).
struct ParameterSetting {
  std::string name;
  ParameterValue value;
  bool operator==(const ParameterSetting&) const = default;
};

// The actor as the action finds it.
struct ActionStart {
  ActorFrame frame;  // the actor's frame: parameters in the actor's frame are relative to it
  Pose pose;         // world pose at `time`
  double time = 0.0;
};

struct ActionInputs {
  const CharacterModel* model = nullptr;
  const PreparedStyle* style = nullptr;
  std::vector<ParameterSetting> settings;
  ActionStart start;
  const WorldView* world = nullptr;
  double fps = 30.0;  // the final-cut's frame rate: key-times fall on its frames
  // When the action's goal is due, as the director placed it (nullopt before it has been):
  // a target naming another actor's handle means where that handle is then, so models read
  // moving targets at it (target_time below).
  std::optional<double> goal_time = std::nullopt;
};

// The time moving targets are read at: the goal's, else the action's start.
inline double target_time(const ActionInputs& in) { return in.goal_time.value_or(in.start.time); }

enum class ValueSource { kExplicit, kStyle, kModel };
const char* value_source_name(ValueSource source);

// A parameter's value for this execution and where it came from.
struct BoundParameter {
  std::string name;
  ParameterValue value;
  ValueSource source = ValueSource::kModel;
  std::optional<std::string> report;  // the range policy's report, when it acted
};

// A finding of validation: an error stops the action before any work; a note (a clamp) does
// not.
struct Finding {
  std::string parameter;  // empty for findings about the inputs as a whole
  std::string message;
  bool error = true;
};

enum class GoalKind { kPosition, kDirection };

// A goal the action promises (thesis 5.1.2): `handle` at `target` (kPosition), or `axis` of the
// handle's bodypart pointing from the handle at `target` (kDirection), at canonical time
// `canonical`, within `tolerance` (metres or radians).
struct ActionGoal {
  std::string name;
  GoalKind kind = GoalKind::kPosition;
  BodyPoint handle;
  double canonical = 0.0;
  Vec3 target{0.0};                       // world
  std::optional<BodyPoint> target_point;  // instead: a point of the actor itself, as it moves
  Vec3 axis{0.0, 0.0, 1.0};
  double tolerance = 0.0;
};

// A motion model's bracketing key (thesis 3.5 step 2d): a canonical time whose pose the
// constraint engine keys on these groups.
struct BracketTime {
  double canonical = 0.0;
  GroupSet groups = kNoGroups;
};

struct MotionModelOutput {
  ClipPtr motion;                  // world, full complement, the action's whole interval
  std::vector<KeyTime> key_times;  // seconds of animation time
  std::vector<ActionInvariant> invariants;
  std::vector<BracketTime> brackets;
  std::vector<ActionGoal> goals;
  std::vector<BoundParameter> parameters;
  std::vector<std::string> reports;    // what the range policies did, and other notes
  std::optional<ReleasePlan> release;  // a throw's: the body held leaves the hand here
  std::optional<GraspPlan> grasp;      // a catch's: the hand takes the body here
};

}  // namespace shaker::motion
