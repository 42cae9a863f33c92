// The ground truth of one rendered frame (issue 18), as the ground-truth pass reads it back: per
// pixel, the depth along the camera's optical axis in millimetres (0 where nothing was hit) and
// the segment id of the surface seen there (segments.h: 0 the floor, or nothing). Rows top
// first, like Image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shaker::render {

struct GroundTruth {
  int width = 0;
  int height = 0;
  std::vector<uint16_t> depth_mm;  // width * height
  std::vector<uint16_t> segment;   // width * height

  uint16_t depth_at(int x, int y) const { return depth_mm[size_t(y) * width + x]; }
  uint16_t segment_at(int x, int y) const { return segment[size_t(y) * width + x]; }
};

}  // namespace shaker::render
