// What running a scene computes (MuJoCo's mjData beside scene_model.h's mjModel): per actor, its
// script in progress (the scene's script with the waits its `after`s resolved to), the
// director's state (rough-cut, final-cut, the cache of executions), and what it read from the
// others when it was directed.
#pragma once

#include <string>
#include <vector>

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

struct SceneState {
  std::vector<ActorRun> actors;  // per script of the model
  int passes = 0;                // over the actors, until nothing changed
};

}  // namespace shaker::scene
