// What running a scene computes (MuJoCo's mjData beside scene_model.h's mjModel): per actor, its
// script in progress (the scene's script with the waits its `after`s resolved to), the
// director's state (rough-cut, final-cut, the cache of executions), and what it read from the
// others when it was directed.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "physics/body_trajectory.h"
#include "physics/contact.h"
#include "scene/trigger.h"
#include "script/director.h"

namespace shaker::scene {

struct ActorRun {
  script::Script script;  // the model's, with not_before filled in from the others' timing
  script::DirectorState director;
  int version = 0;  // how many times its final-cut was made
  // The versions of the actors it waits for or aims at, when it was last directed.
  std::vector<int> read_versions;
  // Per action of `script`: its id (the file's, then those triggers' start-actions gave).
  std::vector<std::string> action_ids;
  // Action id -> the earliest it may begin, beside its `after`: a catch begun a natural lead
  // before its grasp (sandbox_loop.h), not a slow-motion reach from the moment it may.
  std::map<std::string, double> earliest;
};

// A trigger that fired (the loop's, scene/sandbox_loop.h), at a frame's time.
struct FiredRecord {
  double t = 0.0;
  std::string name;
  std::vector<TriggerAction> actions;
};

// An actor re-synthesised from `from` (a frame) because a trigger fired at t.
struct ResynthesisRecord {
  double t = 0.0;
  std::string actor;
  double from = 0.0;
};

// The model an action that cannot meet its goal is replaced by: the actor holds still.
inline constexpr const char* kFailedStandIn = "motionless";

// An action that could not meet its goal in the world (a catch out of reach): the director left
// it out (the actor holds still in its place) and the triggers heard of it at t.
struct FailureRecord {
  double t = 0.0;
  int actor = 0;       // script index
  std::string action;  // its id
  std::string message;
};

// What the physics world made of a directed scene (scene_physics.h's simulate stage, the loop's
// last pass): every rigid body frame by frame, the contact events, the connections made, and the
// triggers that fired, the re-syntheses they caused and the actions that failed.
struct SceneBodies {
  std::vector<physics::BodyTrajectory> trajectories;  // per rigid body, in entity order
  std::vector<physics::ContactEvent> events;          // in time order
  std::vector<physics::Connection> connections;       // grasps and releases made, in time order
  std::vector<FiredRecord> fired;                     // in time order
  std::vector<ResynthesisRecord> resyntheses;         // in time order
  std::vector<FailureRecord> failures;                // in time order
  long steps = 0;
  int frames = 0;  // simulated beyond frame 0
};

struct SceneState {
  std::vector<ActorRun> actors;       // per script of the model
  int passes = 0;                     // over the actors, until nothing changed
  std::optional<SceneBodies> bodies;  // once simulated: the scene has rigid bodies
};

}  // namespace shaker::scene
