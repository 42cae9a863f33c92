#include "render/contact_sheet.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "render/font.h"

namespace shaker::render {

std::vector<int> evenly_spaced(int n, int count) {
  std::vector<int> out;
  if (n <= 0 || count <= 0) return out;
  if (count >= n) {
    for (int i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  if (count == 1) return {0};
  for (int k = 0; k < count; ++k) {
    // Rounded, exact at both ends, strictly increasing because count < n.
    out.push_back(int((long long)k * (n - 1) * 2 / (count - 1) + 1) / 2);
  }
  return out;
}

namespace {
constexpr int kGap = 4;
constexpr int kLabel = kGlyphCellHeight + 4;
}  // namespace

ContactSheet::ContactSheet(int w, int h, int columns, int rows) : columns_(columns), rows_(rows) {
  if (columns < 1 || rows < 1) throw Error("a contact sheet needs at least one column and row");
  factor_ = std::max(1, (w + 319) / 320);
  thumb_w_ = w / factor_;
  thumb_h_ = h / factor_;
}

void ContactSheet::add(const Image& frame, int frame_number) {
  if (int(thumbs_.size()) >= columns_ * rows_) throw Error("contact sheet is full");
  Image t(thumb_w_, thumb_h_);
  blit_downscaled(frame, factor_, t, 0, 0);
  thumbs_.push_back(std::move(t));
  numbers_.push_back(frame_number);
}

Image ContactSheet::finish() const {
  const int n = int(thumbs_.size());
  const int cols = std::max(1, std::min(columns_, n));
  const int rows = std::max(1, (n + cols - 1) / cols);
  const int cell_w = thumb_w_ + kGap, cell_h = thumb_h_ + kLabel + kGap;
  Image sheet(kGap + cols * cell_w, kGap + rows * cell_h, 0x202020ffu);
  for (int i = 0; i < n; ++i) {
    const int x = kGap + (i % cols) * cell_w, y = kGap + (i / cols) * cell_h;
    for (int r = 0; r < thumb_h_; ++r) {
      std::copy_n(thumbs_[i].pixel(0, r), size_t(thumb_w_) * 4, sheet.pixel(x, y + r));
    }
    draw_text(sheet, x, y + thumb_h_ + 2, "frame " + std::to_string(numbers_[i]), 1, 0xe0e0e0ffu);
  }
  return sheet;
}

}  // namespace shaker::render
