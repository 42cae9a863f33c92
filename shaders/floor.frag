#version 450
#extension GL_GOOGLE_include_directive : require
// Floor shading: a grid of lines every floor_area.w metres (antialiased by screen-space
// derivatives), shadowed, fading into the sky colour towards the floor's edge.
#include "globals.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 0) out vec4 out_colour;

void main() {
  vec2 p = world_pos.xz / g.floor_area.w;
  vec2 w = fwidth(p);
  vec2 d = abs(fract(p - 0.5) - 0.5) / max(w, vec2(1e-4));
  float line = 1.0 - clamp(min(d.x, d.y) - 0.5, 0.0, 1.0);
  vec3 base = mix(vec3(0.62, 0.63, 0.60), vec3(0.36, 0.37, 0.36), line);
  float lit = g.params.y + (1.0 - g.params.y) * g.light_dir.y * light_visibility(world_pos);
  vec2 r = abs(world_pos.xz - g.floor_area.xy) / g.floor_area.z;
  float fade = smoothstep(0.6, 1.0, max(r.x, r.y));
  out_colour = vec4(mix(base * lit, g.sky.rgb, fade), 1.0);
}
