// What running a scene computes (MuJoCo's mjData beside scene_model.h's mjModel): per actor, its
// script in progress (the scene's script with the waits its `after`s resolved to), the
// director's state (rough-cut, final-cut, the cache of executions), and what it read from the
// others when it was directed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "physics/body_trajectory.h"
#include "physics/contact.h"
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
};

// What the physics world made of a directed scene (scene_physics.h's simulate stage): every
// rigid body frame by frame, the contact events, and the connections the actions planned.
struct SceneBodies {
  std::vector<physics::BodyTrajectory> trajectories;  // per rigid body, in entity order
  std::vector<physics::ContactEvent> events;          // in time order
  std::vector<physics::Connection> connections;       // grasps and releases made
  long steps = 0;
};

struct SceneState {
  std::vector<ActorRun> actors;       // per script of the model
  int passes = 0;                     // over the actors, until nothing changed
  std::optional<SceneBodies> bodies;  // once simulated: the scene has rigid bodies
};

}  // namespace shaker::scene
