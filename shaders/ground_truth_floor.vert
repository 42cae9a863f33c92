#version 450
#extension GL_GOOGLE_include_directive : require
// The floor in the ground-truth pass: the whole rectangle floor.vert draws as nine cells, as one
// quad on y = 0 (segment id 0; depth from the rasteriser, exact on a plane).
#include "globals.glsl"

layout(location = 0) out vec3 unit_pos;
layout(location = 1) flat out vec3 unit_eye;
layout(location = 2) flat out uint id;

void main() {
  const vec2 corners[6] =
      vec2[](vec2(0, 0), vec2(0, 1), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(1, 0));
  vec2 lo = g.floor_area.xy - g.floor_area.z, hi = g.floor_area.xy + g.floor_area.z;
  vec2 floor_xz = mix(lo, hi, corners[gl_VertexIndex]);
  unit_pos = vec3(0.0);
  unit_eye = vec3(0.0);
  id = 0u;
  gl_Position = g.view_proj * vec4(floor_xz.x, 0.0, floor_xz.y, 1.0);
}
