// The overlay's font, built into the binary (no font files at run time): hand-drawn 5x7 glyphs
// in 6x10 cells for printable ASCII (g j p q y and the comma descend below the baseline); any
// other character is drawn as a hollow box.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace shaker::render {

inline constexpr int kGlyphCellWidth = 6;
inline constexpr int kGlyphCellHeight = 10;  // 7 to the baseline, 2 of descender, 1 spacing
inline constexpr int kGlyphCells = 96;       // cell c holds ASCII 32 + c; cell 95 the hollow box

// The atlas: kGlyphCells cells side by side, one byte per pixel (255 ink, 0 none), row-major,
// kGlyphCells * kGlyphCellWidth wide and kGlyphCellHeight high.
std::vector<uint8_t> font_atlas();
// The atlas cell that draws character c.
int glyph_cell(char c);
// True when the font has a glyph of its own for c.
bool has_glyph(char c);

}  // namespace shaker::render
