// An RGBA8 image in memory (row-major, top row first) and the operations the frame outputs and
// the golden-image tests need: PNG writing (to a temporary file renamed into place, so a failed
// run leaves no partial image) and reading, comparison with a tolerance, a difference image,
// and text drawn with the built-in font.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace shaker::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4

  Image() = default;
  Image(int w, int h, uint32_t fill_rgba = 0x000000ffu);
  uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * width + x) * 4]; }
  const uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// Writes an RGB PNG (alpha dropped) via `path`.tmp and a rename. Throws shaker::Error naming
// the path when it cannot be written.
void write_png(const Image& image, const std::string& path);
// Reads an 8-bit RGB or RGBA PNG.
Image read_png(const std::string& path);
// A 16-bit greyscale PNG of width * height samples, rows top first (ground truth: depth in mm,
// segment ids), written the same way; and read back.
void write_png16(const std::vector<uint16_t>& samples, int width, int height,
                 const std::string& path);
std::vector<uint16_t> read_png16(const std::string& path, int& width, int& height);

struct ImageDifference {
  int differing_pixels = 0;  // pixels with some channel off by more than the tolerance
  int max_channel_difference = 0;
};

// Compares RGB channels; throws when the sizes differ.
ImageDifference compare_images(const Image& a, const Image& b, int tolerance);
// |a - b| per channel, scaled by `gain` (clamped) for visibility; pixels beyond the tolerance
// are drawn in pure red.
Image difference_image(const Image& a, const Image& b, int tolerance, int gain = 4);

// Copies `src` scaled down by an integer factor (box filter) into dst at (x, y), clipped.
void blit_downscaled(const Image& src, int factor, Image& dst, int x, int y);
// Draws `text` with the built-in font at pixel (x, y) (top-left), each font pixel scale x scale.
void draw_text(Image& dst, int x, int y, std::string_view text, int scale, uint32_t rgba);

}  // namespace shaker::render
