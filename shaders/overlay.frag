#version 450
#extension GL_GOOGLE_include_directive : require
#include "globals.glsl"

layout(location = 0) in vec2 atlas_uv;
layout(location = 1) in vec4 colour;
layout(location = 0) out vec4 out_colour;

void main() {
  if (texture(font_atlas, atlas_uv).r < 0.5) discard;
  out_colour = colour;
}
