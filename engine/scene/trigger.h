// Triggers (issue 14; ASAM OpenSCENARIO 1.x's trigger algebra, docs/scene-format.md "Triggers"):
// a trigger is an OR of condition groups, each an AND of conditions; each condition has an edge
// and a delay, and a trigger fires at most `max_count` times. Its actions edit actors' scripts
// or act on bodies. Plain data, read from the scene file and kept in the SceneModel; evaluating
// them frame by frame is trigger_eval.h's, and knows nothing of Bullet.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/math.h"
#include "script/script.h"

namespace shaker::scene {

// Against the previous frame's value (OpenSCENARIO's conditionEdge): rising, true now and false
// before; falling, the reverse; either; none, true whenever the value is. The first frame
// evaluated has no previous one, so an edge needs a second frame.
enum class Edge { kRising, kFalling, kRisingOrFalling, kNone };

enum class ConditionKind {
  kTime,          // simulation time at or past `at`
  kContactBegin,  // a contact between `a` and `b` began this frame
  kContactEnd,    // a contact between `a` and `b` ended this frame
  kEnterRegion,   // `entity` is inside the box [min, max]
  kLeaveRegion,   // `entity` is outside the box [min, max]
  kAtRest,        // `entity`'s speed has stayed below `speed` for `duration` seconds
  kKeyTime,       // `actor`'s action `action` reached its key-time `key_time` this frame
  kActionFailed,  // `actor`'s action `action` was reported unable to meet its goal this frame
};

struct Condition {
  ConditionKind kind = ConditionKind::kTime;
  Edge edge = Edge::kRising;
  double delay = 0.0;  // seconds from the edge until the condition reports true
  double at = 0.0;     // kTime, seconds
  // Contacts: an entity (any of its bodyparts) or ENTITY.PART; `b` empty: anything.
  std::string a, b;
  std::string entity;  // regions and rest: NAME or ACTOR.BODYPART
  Vec3 min{0.0}, max{0.0};
  double speed = 0.05;                  // kAtRest, m/s
  double duration = 0.5;                // kAtRest, seconds
  std::string actor, action, key_time;  // kKeyTime (key_time as the model names it), kActionFailed
  SourceLocation where;
};

struct ConditionGroup {
  std::vector<Condition> all;  // AND
};

enum class TriggerActionKind {
  kStartAction,   // `actor` performs `start` after its current action, or interrupting it
  kSetParameter,  // `actor`'s not-yet-started action `action` gets `parameter` = `value`
  kGrasp,         // `actor`'s `hand` takes `body`
  kRelease,       // `actor`'s `hand` lets go
  kSetVelocity,   // `body`'s linear (and angular) velocity
  kApplyImpulse,  // an impulse (N s) on `body`, at its centre or at `point`
  kMoveProp,      // `body` (kinematic) along `path` at `speed` or over `duration`
};

enum class StartMode { kAfterCurrent, kInterrupt };

struct TriggerAction {
  TriggerActionKind kind = TriggerActionKind::kStartAction;
  std::string actor;
  int actor_script = -1;  // resolved: the index of the actor's script
  StartMode mode = StartMode::kAfterCurrent;
  script::ScriptAction start;    // kStartAction, as an [[actor.action]] reads
  std::string start_id;          // its id
  std::string action;            // kSetParameter: the action's id
  int action_index = -1;         // resolved
  std::string parameter, value;  // kSetParameter: NAME and VALUE as `shaker act` takes them
  std::string hand = "right";    // kGrasp, kRelease
  std::string body;              // kGrasp and the body actions
  Vec3 velocity{0.0}, angular_velocity{0.0};
  Vec3 impulse{0.0};
  std::optional<Vec3> point;       // kApplyImpulse: world point, else the centre
  std::vector<Vec3> path;          // kMoveProp: world points, from where the body is
  double speed = 1.0;              // kMoveProp, m/s
  std::optional<double> duration;  // kMoveProp: s over the whole path, instead of the speed
  SourceLocation where;
};

struct Trigger {
  std::string name;
  int max_count = 1;                   // OpenSCENARIO's maximumExecutionCount
  std::vector<ConditionGroup> any;     // OR
  std::vector<TriggerAction> actions;  // in order, when it fires
  SourceLocation where;
};

// The scene file's words for them ("start-action", "interrupt"): the event log writes them too.
const char* trigger_action_kind_name(TriggerActionKind kind);
const char* start_mode_name(StartMode mode);

}  // namespace shaker::scene
