#version 450
#extension GL_GOOGLE_include_directive : require
// The floor: one quad on y = 0 generated from the vertex index (no vertex buffer).
#include "globals.glsl"

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 light_coord;

void main() {
  const vec2 corners[6] =
      vec2[](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(1, -1));
  vec2 c = corners[gl_VertexIndex];
  world_pos = vec3(g.floor_area.x + c.x * g.floor_area.z, 0.0, g.floor_area.y + c.y * g.floor_area.z);
  light_coord = shadow_coord(world_pos);
  gl_Position = g.view_proj * vec4(world_pos, 1.0);
}
