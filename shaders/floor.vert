#version 450
#extension GL_GOOGLE_include_directive : require
// The floor on y = 0, generated from the vertex index (no vertex buffer): a 3x3 grid of quads
// whose middle cell (vertices 0..5) is the rectangle shadows can fall on, drawn with the
// shadow lookup; the eight around it (vertices 6..53) are drawn without.
#include "globals.glsl"

layout(location = 0) out vec2 grid_pos;
layout(location = 1) out vec3 light_coord;
layout(location = 2) out vec2 edge_pos;

void main() {
  const vec2 corners[6] =
      vec2[](vec2(0, 0), vec2(0, 1), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(1, 0));
  const ivec2 cells[9] = ivec2[](ivec2(1, 1), ivec2(0, 0), ivec2(1, 0), ivec2(2, 0), ivec2(0, 1),
                                 ivec2(2, 1), ivec2(0, 2), ivec2(1, 2), ivec2(2, 2));
  ivec2 cell = cells[gl_VertexIndex / 6];
  vec2 c = corners[gl_VertexIndex % 6];
  vec2 lo = g.floor_area.xy - g.floor_area.z, hi = g.floor_area.xy + g.floor_area.z;
  vec2 a = clamp(g.floor_shadow.xy, lo, hi), b = clamp(g.floor_shadow.zw, lo, hi);
  vec2 edges0[3] = vec2[](lo, a, b), edges1[3] = vec2[](a, b, hi);
  vec2 p0 = vec2(edges0[cell.x].x, edges0[cell.y].y), p1 = vec2(edges1[cell.x].x, edges1[cell.y].y);
  vec2 floor_xz = mix(p0, p1, c);
  // Half a cell off, so that the fragment shader finds the lines at fract() = 0.5.
  grid_pos = floor_xz / g.floor_area.w - 0.5;
  edge_pos = (floor_xz - g.floor_area.xy) / g.floor_area.z;
  vec3 world_pos = vec3(floor_xz.x, 0.0, floor_xz.y);
  light_coord = shadow_coord(world_pos);
  gl_Position = g.view_proj * vec4(world_pos, 1.0);
}
