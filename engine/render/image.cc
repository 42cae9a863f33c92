#include "render/image.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "render/font.h"

namespace shaker::render {

Image::Image(int w, int h, uint32_t fill) : width(w), height(h), rgba(size_t(w) * h * 4) {
  for (size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = uint8_t(fill >> 24);
    rgba[i + 1] = uint8_t(fill >> 16);
    rgba[i + 2] = uint8_t(fill >> 8);
    rgba[i + 3] = uint8_t(fill);
  }
}

namespace {

// libpng reports errors by longjmp; these functions keep C++ objects out of the jumped-over
// frames and return false on failure.
bool write_png_file(FILE* f, int width, int height, int bit_depth, int colour_type,
                    const uint8_t* rows, size_t row_bytes) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  // Fast compression: frames are many, and for the video they are intermediate. libpng's
  // default tries all five row filters on every row, which costs more than the deflate; the
  // Sub filter alone at level 2 is 2.5x faster and no larger on rendered frames (measured:
  // 28 vs 70 ms, 165 vs 166 kB for a 1280x720 preview frame).
  png_set_compression_level(png, 2);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, width, height, bit_depth, colour_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);  // the rows hold host-order (little-endian) samples
  for (int y = 0; y < height; ++y) png_write_row(png, rows + size_t(y) * row_bytes);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Writes via `path`.tmp and a rename.
void write_png_rows(const std::string& path, int width, int height, int bit_depth, int colour_type,
                    const uint8_t* rows, size_t row_bytes) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error("cannot write '" + tmp + "': " + std::strerror(errno));
  const bool ok = write_png_file(f, width, height, bit_depth, colour_type, rows, row_bytes);
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw Error("cannot write '" + tmp + "'" +
                (closed ? "" : std::string(": ") + std::strerror(errno)));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }
}

// A 16-bit greyscale PNG into `samples` (malloc'd, host order).
bool read_png16_file(FILE* f, int* width, int* height, int* bad_format, uint16_t** samples) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  if (png_get_bit_depth(png, info) != 16 || png_get_color_type(png, info) != PNG_COLOR_TYPE_GRAY) {
    *bad_format = 1;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_swap(png);
  *width = int(png_get_image_width(png, info));
  *height = int(png_get_image_height(png, info));
  *samples = static_cast<uint16_t*>(std::malloc(size_t(*width) * *height * 2));
  if (!*samples) png_error(png, "out of memory");
  for (int y = 0; y < *height; ++y) {
    png_read_row(png, reinterpret_cast<uint8_t*>(*samples + size_t(y) * *width), nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// Reads into `out` (resized by the caller after a header pass would need C++ in the jump
// scope, so the pixels go to a malloc'd buffer).
bool read_png_file(FILE* f, int* width, int* height, int* bad_format, uint8_t** pixels) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  const int depth = png_get_bit_depth(png, info);
  const int type = png_get_color_type(png, info);
  if (depth != 8 || (type != PNG_COLOR_TYPE_RGB && type != PNG_COLOR_TYPE_RGBA)) {
    *bad_format = 1;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (type == PNG_COLOR_TYPE_RGB) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  *width = int(png_get_image_width(png, info));
  *height = int(png_get_image_height(png, info));
  *pixels = static_cast<uint8_t*>(std::malloc(size_t(*width) * *height * 4));
  if (!*pixels) png_error(png, "out of memory");
  for (int y = 0; y < *height; ++y) png_read_row(png, *pixels + size_t(y) * *width * 4, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0) throw Error("write_png: empty image for " + path);
  std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
  for (size_t i = 0, n = size_t(image.width) * image.height; i < n; ++i) {
    std::memcpy(&rgb[i * 3], &image.rgba[i * 4], 3);
  }
  write_png_rows(path, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, rgb.data(),
                 size_t(image.width) * 3);
}

void write_png16(const std::vector<uint16_t>& samples, int width, int height,
                 const std::string& path) {
  if (width <= 0 || height <= 0 || samples.size() != size_t(width) * height) {
    throw Error("write_png16: " + std::to_string(samples.size()) + " samples for a " +
                std::to_string(width) + "x" + std::to_string(height) + " image (" + path + ")");
  }
  write_png_rows(path, width, height, 16, PNG_COLOR_TYPE_GRAY,
                 reinterpret_cast<const uint8_t*>(samples.data()), size_t(width) * 2);
}

std::vector<uint16_t> read_png16(const std::string& path, int& width, int& height) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  int bad_format = 0;
  uint16_t* samples = nullptr;
  const bool ok = read_png16_file(f, &width, &height, &bad_format, &samples);
  std::fclose(f);
  if (!ok) {
    std::free(samples);
    throw Error(path + (bad_format ? ": expected a 16-bit greyscale PNG" : ": not a valid PNG"));
  }
  std::vector<uint16_t> out(samples, samples + size_t(width) * height);
  std::free(samples);
  return out;
}

Image read_png(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  int w = 0, h = 0, bad_format = 0;
  uint8_t* pixels = nullptr;
  const bool ok = read_png_file(f, &w, &h, &bad_format, &pixels);
  std::fclose(f);
  if (!ok) {
    std::free(pixels);
    throw Error(path + (bad_format ? ": expected an 8-bit RGB or RGBA PNG" : ": not a valid PNG"));
  }
  Image im(w, h);
  std::memcpy(im.rgba.data(), pixels, im.rgba.size());
  std::free(pixels);
  return im;
}

ImageDifference compare_images(const Image& a, const Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height) {
    throw Error("compare_images: sizes differ (" + std::to_string(a.width) + "x" +
                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                std::to_string(b.height) + ")");
  }
  ImageDifference d;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    d.max_channel_difference = std::max(d.max_channel_difference, m);
    if (m > tolerance) ++d.differing_pixels;
  }
  return d;
}

Image difference_image(const Image& a, const Image& b, int tolerance, int gain) {
  compare_images(a, b, tolerance);  // size check
  Image d(a.width, a.height);
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) {
      const int v = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
      m = std::max(m, v);
      d.rgba[i + c] = uint8_t(std::min(255, v * gain));
    }
    if (m > tolerance) d.rgba[i] = 255, d.rgba[i + 1] = 0, d.rgba[i + 2] = 0;
  }
  return d;
}

void blit_downscaled(const Image& src, int factor, Image& dst, int x0, int y0) {
  const int w = src.width / factor, h = src.height / factor, n = factor * factor;
  for (int y = 0; y < h; ++y) {
    if (y0 + y < 0 || y0 + y >= dst.height) continue;
    for (int x = 0; x < w; ++x) {
      if (x0 + x < 0 || x0 + x >= dst.width) continue;
      int sum[3] = {0, 0, 0};
      for (int j = 0; j < factor; ++j) {
        for (int i = 0; i < factor; ++i) {
          const uint8_t* p = src.pixel(x * factor + i, y * factor + j);
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      }
      uint8_t* q = dst.pixel(x0 + x, y0 + y);
      for (int c = 0; c < 3; ++c) q[c] = uint8_t((sum[c] + n / 2) / n);
      q[3] = 255;
    }
  }
}

void draw_text(Image& dst, int x0, int y0, std::string_view text, int scale, uint32_t rgba) {
  static const std::vector<uint8_t> atlas = font_atlas();
  const int aw = kGlyphCells * kGlyphCellWidth;
  for (size_t k = 0; k < text.size(); ++k) {
    const int cell = glyph_cell(text[k]);
    for (int gy = 0; gy < kGlyphCellHeight; ++gy) {
      for (int gx = 0; gx < kGlyphCellWidth; ++gx) {
        if (!atlas[size_t(gy) * aw + cell * kGlyphCellWidth + gx]) continue;
        for (int sy = 0; sy < scale; ++sy) {
          for (int sx = 0; sx < scale; ++sx) {
            const int x = x0 + int(k) * kGlyphCellWidth * scale + gx * scale + sx;
            const int y = y0 + gy * scale + sy;
            if (x < 0 || y < 0 || x >= dst.width || y >= dst.height) continue;
            uint8_t* p = dst.pixel(x, y);
            p[0] = uint8_t(rgba >> 24), p[1] = uint8_t(rgba >> 16), p[2] = uint8_t(rgba >> 8);
            p[3] = 255;
          }
        }
      }
    }
  }
}

}  // namespace shaker::render
