// `shaker preview FILE --out DIR --ground-truth` as a user runs it (issue 18): the ground-truth
// files beside the frames, the same bytes from two runs, validation clean, and the option's
// misuse reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.h"

namespace {

namespace fs = std::filesystem;

using shaker::test::run_shaker_merged;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SHAKER_BINARY_DIR) / "preview_ground_truth_test_out" / name;
  fs::remove_all(p);
  return p;
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(PreviewGroundTruth, FilesBesideTheFramesAndTheSameBytesTwice) {
  const fs::path a = scratch("a"), b = scratch("b");
  const std::string args =
      " --size 160x96 --every 30 --no-video --cameras wide,close "
      "--ground-truth --validate";
  auto r = run_shaker_merged("preview demo --out " + a.string() + args);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("validation:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/cameras.json"), std::string::npos) << r.output;
  r = run_shaker_merged("preview demo --out " + b.string() + args);
  ASSERT_EQ(r.status, 0) << r.output;
  // The demo lasts 6.8 s: frames 0, 30, ..., 180.
  for (const char* cam : {"wide", "close"}) {
    for (int f = 0; f <= 180; f += 30) {
      char name[40];
      std::snprintf(name, sizeof name, "%s/depth_%06d.png", cam, f);
      EXPECT_TRUE(fs::exists(a / name)) << name;
      std::snprintf(name, sizeof name, "%s/segment_%06d.png", cam, f);
      EXPECT_TRUE(fs::exists(a / name)) << name;
    }
    EXPECT_TRUE(fs::exists(a / cam / "keypoints.jsonl"));
    EXPECT_TRUE(fs::exists(a / cam / "coco.json"));
  }
  // One actor named "actor" throughout, whichever motion it plays.
  const std::string segments = contents(a / "segments.json");
  EXPECT_NE(segments.find("{\"id\": 3, \"entity\": \"actor\", \"bodypart\": \"Chest\", "
                          "\"kind\": \"bodypart\"}"),
            std::string::npos)
      << segments;
  const std::string cameras = contents(a / "cameras.json");
  EXPECT_NE(cameras.find("{\"name\": \"wide\", \"width\": 160, \"height\": 96, \"fx\": "),
            std::string::npos)
      << cameras;
  const std::vector<std::string> listed = files(a);
  ASSERT_EQ(listed, files(b));
  for (const std::string& f : listed) EXPECT_TRUE(contents(a / f) == contents(b / f)) << f;
}

TEST(PreviewGroundTruth, NeedsAnOutputDirectory) {
  const auto r = run_shaker_merged("preview demo --window --ground-truth", "env DISPLAY=:0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--ground-truth writes files: it needs --out DIR"), std::string::npos)
      << r.output;
  const auto t =
      run_shaker_merged("preview demo --out " + scratch("typo").string() + " --ground-truht");
  EXPECT_EQ(t.status, 1);
  EXPECT_NE(t.output.find("did you mean '--ground-truth'?"), std::string::npos) << t.output;
}

}  // namespace
