// `shaker bench preview` (issue 10): both lines in the field order, 91 frames (the
// check-watch style's 3 s at 30 fps), a total no shorter than the rendering it contains.
#include <gtest/gtest.h>

#include <regex>

#include "render/video.h"
#include "run_command.h"

namespace shaker::test {
namespace {

TEST(BenchPreview, PrintsRenderAndTotalTimesAndTheirRatio) {
  const CommandResult r = run_shaker("bench preview");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::regex line(
      "(preview|preview-video): frames=91 render_ms=([0-9.]+) total_ms=([0-9.]+) "
      "ratio=([0-9.]+)\n");
  int lines = 0;
  for (std::sregex_iterator it(r.out.begin(), r.out.end(), line), end; it != end; ++it, ++lines) {
    const double a = std::stod((*it)[2]), b = std::stod((*it)[3]);
    EXPECT_GT(a, 0.0);
    EXPECT_GE(b, a * 0.95) << "writing the frames includes rendering them";
    EXPECT_NEAR(std::stod((*it)[4]), b / a, 0.01);
  }
  EXPECT_EQ(lines, render::find_ffmpeg().empty() ? 1 : 2) << r.out;
  EXPECT_NE(r.err.find("PNG encoding alone"), std::string::npos) << r.err;
}

TEST(BenchPreview, BadUsageIsRefused) {
  const CommandResult r = run_shaker("bench preview --frames 3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("shaker bench preview [--device NAME]"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace shaker::test
