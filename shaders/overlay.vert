#version 450
#extension GL_GOOGLE_include_directive : require
// Text overlay: one instance per character, a quad of the glyph's cell in pixel coordinates.
#include "globals.glsl"

layout(location = 0) in vec4 glyph;  // x, y (top-left, pixels), atlas cell, pixel scale
layout(location = 1) in vec4 in_colour;
layout(location = 0) out vec2 atlas_uv;
layout(location = 1) out vec4 colour;

const float kCellW = 6.0, kCellH = 10.0, kCells = 96.0;  // engine/render/font.h

void main() {
  const vec2 corners[6] =
      vec2[](vec2(0, 0), vec2(0, 1), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(1, 0));
  vec2 c = corners[gl_VertexIndex];
  vec2 px = glyph.xy + c * vec2(kCellW, kCellH) * glyph.w;
  atlas_uv = vec2((glyph.z + c.x) / kCells, c.y);
  colour = in_colour;
  gl_Position = vec4(px * g.viewport.zw * 2.0 - 1.0, 0.0, 1.0);
}
