#version 450
#extension GL_GOOGLE_include_directive : require
// Floor shading: a grid of lines every floor_area.w metres (antialiased by screen-space
// derivatives), lit by the light and the ambient, fading into the sky colour towards the floor's
// edge. Kept short: on lavapipe this shader runs for most pixels of the image, so what is affine
// on the floor comes interpolated from floor.vert, and the shadow lookup is compiled in only for
// the floor's middle cell, where shadows can fall.
#include "globals.glsl"

layout(location = 0) in vec2 grid_pos;  // in grid cells, lines at the integers
layout(location = 1) in vec3 light_coord;
layout(location = 2) in vec2 edge_pos;  // -1..1 from the floor's centre to its edges
layout(location = 0) out vec4 out_colour;

void main() {
  vec2 d = abs(fract(grid_pos) - 0.5) / fwidth(grid_pos);
  float line = clamp(min(d.x, d.y) - 0.5, 0.0, 1.0);
  float visible = kShadowed ? light_visibility(light_coord) : 1.0;
  float lit = kAmbient + kDiffuse * kLightDir.y * visible;
  vec2 r = abs(edge_pos);
  float fade = smoothstep(0.6, 1.0, max(r.x, r.y));
  vec3 base = mix(vec3(0.36, 0.37, 0.36), vec3(0.62, 0.63, 0.60), line);
  out_colour = vec4(mix(base * lit, kSky, fade), 1.0);
}
