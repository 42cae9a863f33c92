// A contact sheet: a grid of evenly spaced frames, each labelled with its frame number.
#pragma once

#include <vector>

#include "render/image.h"

namespace shaker::render {

// Up to `count` indices into [0, n), evenly spaced, first and last included.
std::vector<int> evenly_spaced(int n, int count);

class ContactSheet {
 public:
  // Thumbnails are the frames scaled down by an integer factor to at most 320 pixels wide.
  ContactSheet(int frame_width, int frame_height, int columns, int rows);
  void add(const Image& frame, int frame_number);
  // The sheet (a dark background, thumbnails left to right, top to bottom).
  Image finish() const;

 private:
  int factor_, thumb_w_, thumb_h_, columns_, rows_;
  std::vector<Image> thumbs_;
  std::vector<int> numbers_;
};

}  // namespace shaker::render
