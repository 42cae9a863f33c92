#version 450
#extension GL_GOOGLE_include_directive : require
// The ground-truth pass over the instanced shapes (engine/render/ground_truth_pass.h): the same
// instances and meshes as mesh.vert, passing on what ground_truth.frag needs to put the depth on
// the model's exact surface rather than on the mesh inscribed in it, and the segment id.
#include "globals.glsl"

layout(location = 0) in vec3 in_pos;
layout(location = 2) in vec4 row0;
layout(location = 3) in vec4 row1;
layout(location = 4) in vec4 row2;
layout(location = 5) in vec4 in_colour;  // w: the segment id (engine/render/segments.h)

// The point on the mesh and the eye, both in the unit mesh's frame: the instance's mapping is
// affine, so the interpolated point is the mesh point the pixel's ray hits, and the ray there is
// a straight line from the eye through it.
layout(location = 0) out vec3 unit_pos;
layout(location = 1) flat out vec3 unit_eye;
layout(location = 2) flat out uint id;

void main() {
  mat4x3 m = transpose(mat3x4(row0, row1, row2));
  mat3 a = mat3(m);
  // a is rotation * scale, so its inverse is diag(1 / |column|^2) * transpose(a).
  vec3 inv_sq = vec3(1.0 / dot(a[0], a[0]), 1.0 / dot(a[1], a[1]), 1.0 / dot(a[2], a[2]));
  unit_eye = inv_sq * ((g.camera_pos.xyz - m[3]) * a);
  unit_pos = in_pos;
  id = uint(in_colour.w);
  gl_Position = g.view_proj * vec4(m * vec4(in_pos, 1.0), 1.0);
}
