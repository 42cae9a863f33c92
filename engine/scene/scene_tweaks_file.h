// The scene file's `[[actor.tweak]]` tables (docs/scene-format.md "Tweaks") into each actor's
// script::Script::tweaks (script/tweak.h): the action named by its id, every field checked,
// each error at its file:line:column with the closest valid name. Internal to scene_file.cc;
// runs after the scripts are read, so that the action ids are known.
#pragma once

#include "scene/scene_file.h"
#include "scene/scene_toml.h"

namespace shaker::scene {

void read_tweaks(const TomlReader& r, const toml::table& root, SceneModel& scene);

}  // namespace shaker::scene
