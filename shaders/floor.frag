#version 450
#extension GL_GOOGLE_include_directive : require
// Floor shading: a grid of lines every floor_area.w metres (antialiased by screen-space
// derivatives), lit by the light (shadowed) and the ambient, fading into the sky colour towards
// the floor's edge. Kept short: on lavapipe this shader runs for most pixels of the image.
#include "globals.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 light_coord;
layout(location = 0) out vec4 out_colour;

void main() {
  vec2 p = world_pos.xz / g.floor_area.w;
  vec2 d = abs(fract(p - 0.5) - 0.5) / fwidth(p);
  float line = 1.0 - clamp(min(d.x, d.y) - 0.5, 0.0, 1.0);
  vec3 base = mix(vec3(0.62, 0.63, 0.60), vec3(0.36, 0.37, 0.36), line);
  float lit = g.params.y + (1.0 - g.params.y) * g.light_dir.y * light_visibility(light_coord);
  vec2 r = abs(world_pos.xz - g.floor_area.xy) / g.floor_area.z;
  float fade = smoothstep(0.6, 1.0, max(r.x, r.y));
  out_colour = vec4(mix(base * lit, g.sky.rgb, fade), 1.0);
}
