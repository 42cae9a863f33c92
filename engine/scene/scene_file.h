// Scene files (docs/scene-format.md): TOML, versioned, read into an immutable SceneModel. Every
// error carries file:line:column and names the offending key; unknown keys, models, styles,
// entities and bodyparts are refused with the closest valid name; a file of a newer version is
// refused saying so; absurd sizes are refused before any work. Loading runs nothing but the
// parser and the scripts' parameter checks.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_model.h"

namespace shaker::scene {

inline constexpr size_t kMaxSceneBytes = size_t(16) << 20;
inline constexpr int kMaxActors = 256;
inline constexpr int kMaxActionsPerActor = 4096;
inline constexpr int kMaxEntities = 65536;

struct SceneLoadOptions {
  // Where styles live (<dir>/<model>/<style>.style): an unknown style is refused with the list
  // of its model's styles. Empty: styles are not checked until the scene runs.
  std::string styles_dir;
  // "ACTOR.ACTION.PARAM=VALUE" (`shaker run --set`): VALUE, read as a TOML value (else as a
  // string), replaces or adds the key PARAM of that action's table before it is read. ACTION is
  // the action's id.
  std::vector<std::string> overrides = {};
};

SceneModel parse_scene(std::string_view text, const std::string& source,
                       const SceneLoadOptions& options = {});

// Reads the file (at most kMaxSceneBytes) and parses it; `path` is the source in messages.
SceneModel load_scene(const std::string& path, const SceneLoadOptions& options = {});

}  // namespace shaker::scene
