// Evaluating triggers (trigger.h) one frame at a time from plain facts, so that the rule stays
// apart from whatever produces the facts (the physics loop fills FrameFacts from Bullet's
// contact events; tests write them by hand). MuJoCo's split: the triggers are the static model,
// TriggerState what evaluating them has accumulated.
#pragma once

#include <deque>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scene/trigger.h"

namespace shaker::scene {

// A contact pair as the physics names it: "ball1", "hero.R_Hand".
struct ContactFact {
  std::string a, b;
};

// Where an entity is and how fast it moves: bodies and props by name, an actor's bodyparts as
// ACTOR.BODYPART (and the actor itself, its root, as ACTOR).
struct EntityFact {
  std::string name;
  Vec3 position{0.0};
  double speed = 0.0;  // m/s
};

struct KeyTimeFact {
  std::string actor, action, key_time;  // key_time as the model names it
};

struct FailedActionFact {
  std::string actor, action;
};

// What happened in one frame.
struct FrameFacts {
  double time = 0.0;                     // seconds, on the scene's frame
  std::vector<ContactFact> began;        // contacts that began this frame
  std::vector<ContactFact> ended;        // and ended
  std::vector<EntityFact> entities;      // every entity a region or rest condition names
  std::vector<KeyTimeFact> key_times;    // reached this frame
  std::vector<FailedActionFact> failed;  // found unable to meet their goals this frame
};

struct ConditionState {
  std::optional<bool> previous;       // the value at the previous frame; none before the first
  std::optional<double> still_since;  // kAtRest: since when the speed has been under its bound
  std::deque<double> pending;         // when edges seen are due, delay after them
};

struct TriggerRun {
  std::vector<ConditionState> conditions;  // its groups' conditions, in order
  int fired = 0;
};

struct TriggerState {
  std::vector<TriggerRun> triggers;  // per trigger
  std::optional<double> last_time;
};

struct FiredTrigger {
  int trigger = 0;  // index in the model's triggers
  std::string name;
  double time = 0.0;
  std::vector<TriggerAction> actions;
};

TriggerState prepare_triggers(std::span<const Trigger> triggers);

// One frame: every condition of every trigger that may still fire is evaluated (none is skipped,
// so each edge is seen against its own previous frame), and the triggers with a group whose
// conditions all report true fire, in the model's order. Throws shaker::Error, leaving `state`
// unchanged, for a state not made for these triggers, a time that is not finite or goes back,
// and a region or rest condition naming an entity the facts lack.
std::vector<FiredTrigger> evaluate_triggers(std::span<const Trigger> triggers,
                                            const FrameFacts& facts, TriggerState& state);

}  // namespace shaker::scene
