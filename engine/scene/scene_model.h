// A scene as its file says it, compiled once and immutable (MuJoCo's mjModel): the entities with
// their components in the registry, and each actor's script with what the scene adds to it —
// each action's id and its `after` (thesis 7.2.1's coordination across actors). What running it
// computes is scene/scene_state.h.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "scene/components.h"
#include "scene/registry.h"
#include "scene/trigger.h"
#include "script/script.h"

namespace shaker::scene {

inline constexpr int kSceneVersion = 1;

// `after = "hero2.greet.release-goal + 0.3"`: the action may start once that action of that
// actor reaches that key-time, plus `offset` seconds.
struct After {
  std::string actor;
  std::string action;      // an action id of that actor
  std::string key_time;    // as written: achieve-goal, release-goal or a key-time of its model
  int actor_script = 0;    // resolved: the index of the actor's script
  int action_index = 0;    // resolved: the action's index in it
  double canonical = 0.0;  // resolved: the key-time's canonical time in that action
  double offset = 0.0;     // seconds
  SourceLocation where;
};

struct SceneAction {
  std::string id;
  std::optional<After> after;
  SourceLocation where;
};

// One actor's script: its level-0 actions (script.h) and, per action, what the scene adds.
struct ActorScript {
  Entity actor;
  script::Script script;
  std::vector<SceneAction> actions;  // parallel to script.actions
};

struct SceneModel {
  std::string source;  // the file as given
  int version = kSceneVersion;
  double fps = 30.0;
  std::optional<double> duration;  // seconds; else until the last action ends
  Registry registry;
  std::vector<ActorScript> scripts;  // in the file's order of actors
  std::vector<Trigger> triggers;     // in the file's order

  // The entity named `name`, or kNoEntity. Through an index of the names extended as entities
  // are named: the parser looks up every name it adds and every reference, and a scan each time
  // made a scene of 65 000 props take 11 s to validate (issue 16: linear work on every input).
  Entity find(std::string_view name) const;
  std::vector<std::string> names() const;
  const std::string& name_of(Entity e) const { return registry.get<Named>(e).name; }

  // find's index (a cache: names are never changed in place; a destroy rebuilds it).
  mutable std::unordered_map<std::string, Entity> name_index_;
  mutable size_t names_indexed_ = 0, index_destroyed_ = 0;
};

}  // namespace shaker::scene
