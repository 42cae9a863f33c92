#version 450
#extension GL_GOOGLE_include_directive : require
// Lambert lighting from one directional light with a shadow map, plus hemispheric ambient.
#include "globals.glsl"

layout(location = 0) in vec3 half_vector;
layout(location = 1) in vec3 world_normal;
layout(location = 2) flat in vec3 colour;
layout(location = 3) in vec3 light_coord;
layout(location = 0) out vec4 out_colour;

void main() {
  vec3 n = normalize(world_normal);
  float diffuse = max(dot(n, kLightDir), 0.0);
  // Surfaces turned from the light need no lookup (about half of a figure's pixels).
  if (diffuse > 0.0) diffuse *= light_visibility_smooth(light_coord);
  float ambient = kAmbient * (0.75 + 0.25 * n.y);
  vec3 h = normalize(half_vector);
  // (n.h)^24 by squaring: pow is costly on a CPU rasterizer.
  float s1 = max(dot(n, h), 0.0), s2 = s1 * s1, s4 = s2 * s2, s8 = s4 * s4;
  float spec = diffuse > 0.0 ? 0.15 * s8 * s8 * s8 : 0.0;
  out_colour = vec4(colour * (ambient + kDiffuse * diffuse) + vec3(spec), 1.0);
}
