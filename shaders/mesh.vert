#version 450
#extension GL_GOOGLE_include_directive : require
// Instanced unit meshes (sphere, box, cylinder) placed by a 3x4 affine matrix per instance.
#include "globals.glsl"

layout(location = 0) in vec3 in_pos;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 row0;
layout(location = 3) in vec4 row1;
layout(location = 4) in vec4 row2;
layout(location = 5) in vec4 in_colour;

// Blinn's half vector between the view and the light: it turns slowly over a shape a few metres
// from the camera, so it comes interpolated rather than found per pixel from the position.
layout(location = 0) out vec3 half_vector;
layout(location = 1) out vec3 world_normal;
layout(location = 2) flat out vec3 colour;
// The shadow-map coordinate is affine in the world position (the light's projection is
// orthographic), so interpolating it is exact; on lavapipe the extra varying costs less than
// the matrix product per pixel (bench ratio 1.78 -> 1.75).
layout(location = 3) out vec3 light_coord;

void main() {
  mat4x3 m = transpose(mat3x4(row0, row1, row2));
  mat3 a = mat3(m);
  vec3 world_pos = m * vec4(in_pos, 1.0);
  // The matrix is rotation * scale, so its inverse transpose is a * diag(1 / |column|^2).
  vec3 inv_sq = vec3(1.0 / dot(a[0], a[0]), 1.0 / dot(a[1], a[1]), 1.0 / dot(a[2], a[2]));
  world_normal = a * (in_normal * inv_sq);
  colour = in_colour.rgb;
  // Normal offset (renderer.cc: 1.5 shadow texels): against acne on slanted lit surfaces.
  light_coord = shadow_coord(world_pos + normalize(world_normal) * g.light_dir.w);
  half_vector = normalize(normalize(g.camera_pos.xyz - world_pos) + g.light_dir.xyz);
  gl_Position = g.view_proj * vec4(world_pos, 1.0);
}
