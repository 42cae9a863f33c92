// Data as the shaders see it (float, std140-compatible: only vec4 and mat4 members). Mirrors
// shaders/globals.glsl and the vertex inputs of shaders/*.vert.
#pragma once

#include <glm/glm.hpp>

namespace shaker::render {

struct GpuGlobals {
  glm::mat4 view_proj;
  glm::mat4 light_view_proj;
  glm::vec4 light_dir;
  glm::vec4 camera_pos;
  glm::vec4 floor_area;    // centre x, centre z, half size, grid spacing
  glm::vec4 viewport;      // width, height, 1/width, 1/height
  glm::vec4 floor_shadow;  // x0, z0, x1, z1: the floor rectangle shadows can fall on
};

// One shape: rows of the 3x4 affine matrix mapping the unit mesh to the world, and its colour
// (rgb; w its segment id, which only the ground-truth pass reads).
struct GpuInstance {
  glm::vec4 row[3];
  glm::vec4 colour;
};

// One character of the overlay: top-left pixel, atlas cell, pixel scale; colour.
struct GpuGlyph {
  glm::vec4 glyph;
  glm::vec4 colour;
};

}  // namespace shaker::render
