// The frames of a run scene for the frame writer and the viewer: every actor in its final-cut's
// pose at each frame's time, the props and rigid bodies as solids of their shapes, the scene's
// cameras as the renderer's.
#pragma once

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/frame_sequence.h"
#include "render/renderer.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::app {

// A scene file loaded (with its --set overrides) and run: every actor directed.
struct DirectedScene {
  scene::SceneModel model;
  scene::SceneState state;
};
DirectedScene direct_scene(scene::SceneModel model);
DirectedScene direct_scene_file(const std::string& path, const std::vector<std::string>& overrides);

// Frames 0 .. floor(end * fps) of the scene.
render::FrameSequence scene_sequence(const scene::SceneModel& scene,
                                     const scene::SceneState& state);

// The renderer's settings for the scene: the image size and the scene's light.
render::RenderSettings scene_render_settings(const scene::SceneModel& scene, int width, int height);

// The scene's cameras; without any, "wide" framing every actor.
std::vector<render::Camera> scene_cameras(const scene::SceneModel& scene);

}  // namespace shaker::app
