// The actors' scripts in a scene file: `[[actor.action]]` tables into each actor's
// script::Script, with each action's id and `after`. Internal to scene_file.cc.
#pragma once

#include "scene/scene_file.h"
#include "scene/scene_toml.h"

namespace shaker::scene {

// Reads the actions of every `[[actor]]` of `root` into scene.scripts (one per actor, in order,
// already created with their actors), then resolves every `after`.
void read_scripts(const TomlReader& r, const toml::table& root, SceneModel& scene,
                  const SceneLoadOptions& options);

}  // namespace shaker::scene
