#version 450
#extension GL_GOOGLE_include_directive : require
// Depth-only pass from the light: the same instances as mesh.vert, no fragment shader.
#include "globals.glsl"

layout(location = 0) in vec3 in_pos;
layout(location = 2) in vec4 row0;
layout(location = 3) in vec4 row1;
layout(location = 4) in vec4 row2;

void main() {
  mat4x3 m = transpose(mat3x4(row0, row1, row2));
  gl_Position = g.light_view_proj * vec4(m * vec4(in_pos, 1.0), 1.0);
}
