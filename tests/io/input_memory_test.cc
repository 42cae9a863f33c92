// The memory bound per input byte of the two text formats (docs/input-limits.md), kept by
// counting every byte allocated while parsing and validating: this binary replaces the global
// operator new and delete with counting ones, so the figures are allocations, not resident
// pages, and do not depend on the machine.
#include <gtest/gtest.h>
#include <malloc.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "io/bvh.h"
#include "skeleton/humanoid.h"
#include "style/style_parser.h"
#include "style/style_validator.h"

namespace {

std::atomic<size_t> g_live{0}, g_peak{0};

void* counted(size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (!p) throw std::bad_alloc();
  const size_t live = g_live += malloc_usable_size(p);
  for (size_t peak = g_peak; live > peak && !g_peak.compare_exchange_weak(peak, live);) {
  }
  return p;
}

void uncounted(void* p) {
  if (!p) return;
  g_live -= malloc_usable_size(p);
  std::free(p);
}

}  // namespace

void* operator new(size_t n) { return counted(n); }
void* operator new[](size_t n) { return counted(n); }
void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, size_t) noexcept { uncounted(p); }
void operator delete[](void* p, size_t) noexcept { uncounted(p); }

namespace shaker {
namespace {

// The most bytes allocated at once while `work` ran, beyond what was live before it.
template <typename Work>
size_t peak_bytes(Work&& work) {
  const size_t before = g_live;
  g_peak = before;
  work();
  return g_peak - before;
}

// `lines` defaults lines of `line_bytes` bytes each (names padded with x), in a valid style.
std::string defaults_style(int lines, size_t line_bytes) {
  std::string s = "style bench\nmotion-model bench\ncharacter humanoid\ndefaults\n";
  char name[32];
  for (int i = 0; i < lines; ++i) {
    const int n = std::snprintf(name, sizeof name, "p%d", i);
    s += name;
    if (line_bytes > size_t(n) + 17) s.append(line_bytes - n - 17, 'x');
    s += " 0.125 -1.5 2.25\n";
  }
  return s +
         "end\nbase-motion b\n  key-times a 0 b 1\n  key 0\n    Neck 0 0\n  end\n"
         "  key 1\n    Neck 10 -5\n  end\nend\n";
}

size_t style_peak(const std::string& text) {
  return peak_bytes([&] {
    const ParsedStyle p = parse_style_syntax(text, "bench.style", humanoid());
    EXPECT_EQ(validate_style(p.style, humanoid(), nullptr, &p.where).size(), 0u);
  });
}

TEST(InputMemory, StyleDefaultsOfSixtyFourBytesTakeUnderTenBytesPerByte) {
  humanoid();                                           // built before counting
  const std::string text = defaults_style(100000, 67);  // the shape of `bench parse`'s style
  const double per_byte = double(style_peak(text)) / double(text.size());
  EXPECT_LT(per_byte, 10.0);
  EXPECT_GT(per_byte, 1.0);  // the counter sees the parse
  std::printf("67-byte lines: %.2f bytes per input byte\n", per_byte);
}

TEST(InputMemory, StyleLinesCostAFixedNumberOfBytesEach) {
  humanoid();
  // The shortest defaults lines of three values ("p12 0.125 -1.5 2.25", about 23 bytes): the
  // bound is per line there (the entry, its location, the duplicate-name table; the parser
  // holds only the line it reads), 200 bytes, under 10 per input byte.
  const int lines = 100000;
  const std::string text = defaults_style(lines, 0);
  const size_t peak = style_peak(text);
  EXPECT_LE(peak / lines, 200u);
  EXPECT_LT(double(peak) / double(text.size()), 10.0);
  std::printf("short lines: %zu bytes per line, %.1f per input byte\n", peak / lines,
              double(peak) / double(text.size()));
}

TEST(InputMemory, BvhValuesTakeAtMostFourBytesPerByte) {
  std::string text =
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\n";
  const int frames = 100000;
  text += "Frames: " + std::to_string(frames) + "\nFrame Time: 0.01\n";
  for (int f = 0; f < frames; ++f) text += "0 0 0 0 0 0\n";
  size_t values = 0;
  const size_t peak = peak_bytes([&] { values = parse_bvh(text, "bench.bvh").values.size(); });
  EXPECT_EQ(values, size_t(6 * frames));
  EXPECT_LE(double(peak), 4.0 * double(text.size()) + 65536.0);
  // A frame count the text cannot hold reserves no more than the text could.
  const std::string lying = text.substr(0, text.find("Frames:")) + "Frames: 100000000\nFrame " +
                            "Time: 0.01\n0 0 0 0 0 0\n";
  const size_t refused = peak_bytes([&] { EXPECT_THROW(parse_bvh(lying, "x.bvh"), Error); });
  EXPECT_LE(double(refused), 4.0 * double(lying.size()) + 65536.0);
}

// The line limit: a 64 MiB channel name is refused at the limit, and neither the work nor the
// message grows with it.
TEST(InputMemory, BvhLongLineIsRefusedAtTheLimit) {
  std::string text = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 1 ";
  text.append(size_t(64) << 20, 'X');
  std::string message;
  const size_t peak = peak_bytes([&] {
    try {
      parse_bvh(text, "long.bvh");
    } catch (const Error& e) {
      message = e.what();
    }
  });
  EXPECT_EQ(message, "long.bvh:5:1: expected a line of at most 1048576 bytes, found " +
                         std::to_string(text.size() - text.rfind('\n') - 1));
  EXPECT_LT(peak, 65536u);
}

}  // namespace
}  // namespace shaker
