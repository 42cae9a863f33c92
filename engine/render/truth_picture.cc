#include "render/truth_picture.h"

#include <algorithm>
#include <cmath>

namespace shaker::render {

namespace {

// Well-separated hues for consecutive ids: the golden angle around the colour wheel.
void id_colour(int id, float rgb[3]) {
  const float h = std::fmod(float(id) * 0.618034f, 1.0f) * 6.0f;
  const float x = 1.0f - std::abs(std::fmod(h, 2.0f) - 1.0f);
  const int sector = int(h);
  const float table[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  for (int c = 0; c < 3; ++c) rgb[c] = 0.25f + 0.75f * table[std::min(sector, 5)][c];
}

}  // namespace

Image truth_picture(const GroundTruth& t, const std::vector<ActorKeypoints>& actors) {
  Image out(t.width, t.height, 0x000000ffu);
  // Depth shading over the range of what is drawn, nearest brightest.
  uint16_t lo = 65535, hi = 0;
  for (const uint16_t d : t.depth_mm) {
    if (d > 0) lo = std::min(lo, d), hi = std::max(hi, d);
  }
  const float range = hi > lo ? float(hi - lo) : 1.0f;
  for (int y = 0; y < t.height; ++y) {
    for (int x = 0; x < t.width; ++x) {
      const uint16_t d = t.depth_at(x, y), id = t.segment_at(x, y);
      if (d == 0) continue;
      const float shade = 1.0f - 0.6f * (float(d - lo) / range);
      float rgb[3] = {0.55f, 0.55f, 0.55f};
      if (id != 0) id_colour(id, rgb);
      uint8_t* p = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = uint8_t(std::lround(255.0f * rgb[c] * shade));
    }
  }
  for (const ActorKeypoints& a : actors) {
    for (const CocoKeypoint& k : a.coco) {
      if (k.flag == 0) continue;
      const int cx = int(std::lround(k.u)), cy = int(std::lround(k.v));
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, t.height - 1); ++y) {
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, t.width - 1); ++x) {
          uint8_t* p = out.pixel(x, y);
          p[0] = 255;
          p[1] = p[2] = k.flag == 2 ? 255 : 40;
        }
      }
    }
  }
  return out;
}

}  // namespace shaker::render
