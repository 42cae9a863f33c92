// The scene file's `[[trigger]]` tables (docs/scene-format.md "Triggers") into
// SceneModel::triggers: every condition and action checked against the scene's entities,
// bodyparts, action ids and key-times, each error at its file:line:column with the closest
// valid name. Internal to scene_file.cc; runs after the scripts are read.
#pragma once

#include "scene/scene_file.h"
#include "scene/scene_toml.h"

namespace shaker::scene {

void read_triggers(const TomlReader& r, const toml::table& root, SceneModel& scene,
                   const SceneLoadOptions& options);

}  // namespace shaker::scene
