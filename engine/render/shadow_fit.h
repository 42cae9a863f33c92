// The directional light's shadow map fitted to a frame: its orthographic view covers the
// casters, narrowed to the part of the light's view that can cast onto what the camera sees, so
// that a close-up spends the map's texels on the few metres in the picture (issue 10: at 512
// texels over a whole stage a chest filling the image showed a stepped self-shadow).
#pragma once

#include <glm/glm.hpp>

#include "render/draw_list.h"

namespace shaker::render {

// The rectangle of the floor (x0, z0, x1, z1) that shadows of `casters` can fall on: the
// casters' box and its projection along the light onto y = 0, with a margin for the filter.
glm::vec4 shadow_footprint(const Bounds& casters, const Vec3& light);

// Orthographic view-projection of the light towards `light` (a unit vector with y > 0) whose
// depth range covers `casters` (Vulkan clip space). Across the light its square covers the
// casters' box as the light sees it, cut to where the light's rays meet the receivers (the
// casters' box down to the floor and the shadow footprint) inside the camera's frustum
// `camera_view_proj` (Vulkan clip space, perspective or orthographic).
glm::mat4 light_view_proj(const Bounds& casters, const Vec3& light,
                          const glm::dmat4& camera_view_proj);

}  // namespace shaker::render
