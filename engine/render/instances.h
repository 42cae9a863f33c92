// The CPU half of a frame: a DrawList turned into GPU instances of the unit meshes (every
// bodypart's shape placed by forward kinematics), the light's shadow frustum fitted around the
// shadow casters, and the overlay's characters.
#pragma once

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/gpu_types.h"

namespace shaker::render {

struct FrameInstances {
  std::vector<GpuInstance> spheres;    // ellipsoids and capsule caps
  std::vector<GpuInstance> boxes;      // boxes and static boxes
  std::vector<GpuInstance> cylinders;  // capsule bodies
  Bounds casters;                      // everything that casts a shadow
};

FrameInstances build_instances(const DrawList& list);

// Unit vector towards the directional light: above, in front of the actors and to their right,
// so shadows fall behind them and towards the default cameras' side.
Vec3 light_direction();

// Orthographic view-projection of the light covering `casters` (Vulkan clip space).
glm::mat4 light_view_proj(const Bounds& casters);

// The text of the overlay: "frame N  t=S.SSS s" at the top left, and each actor's name centred
// above it when the list asks for names.
std::vector<GpuGlyph> build_overlay(const DrawList& list, const CameraView& view, int width,
                                    int height);
// The overlay's first line, e.g. "frame 12  t=0.400 s".
std::string overlay_caption(const DrawList& list);

}  // namespace shaker::render
