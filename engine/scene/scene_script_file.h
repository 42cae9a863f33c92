// The actors' scripts in a scene file: `[[actor.action]]` tables into each actor's
// script::Script, with each action's id and `after`. Internal to the scene module's readers
// (scene_file.cc, scene_triggers_file.cc).
#pragma once

#include "scene/scene_file.h"
#include "scene/scene_toml.h"

namespace shaker::scene {

// Reads the actions of every `[[actor]]` of `root` into scene.scripts (one per actor, in order,
// already created with their actors), then resolves every `after`.
void read_scripts(const TomlReader& r, const toml::table& root, SceneModel& scene,
                  const SceneLoadOptions& options);

// One `[[actor.action]]` table (model, style, id, after, parameters) appended to `out`'s script
// and actions; its id must be new to `out`.
void read_action(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                 const SceneLoadOptions& options, ActorScript& out);

// A parameter's value of `model` as `shaker act` writes it (a target reference resolved, arrays
// as X,Y,Z); errors at `value`.
std::string setting_text(const TomlReader& r, const toml::node& value, std::string_view key,
                         const std::string& model, const SceneModel& scene);

// One parameter KEY = VALUE of action `a`, which is to be `script`'s next action (a target as
// a reference or [x, y, z]); errors at the key.
void read_setting(const TomlReader& r, const toml::key& key, const toml::node& value,
                  const SceneModel& scene, script::Script& script, script::ScriptAction& a);

}  // namespace shaker::scene
