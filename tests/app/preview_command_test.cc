// `shaker preview` as a user runs it: the output layout from a style file, the errors the issue
// lists (unwritable output directory before any work, a window without a display), bad options.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.h"

namespace {

namespace fs = std::filesystem;

using CommandRun = shaker::test::MergedResult;
using shaker::test::run_shaker_merged;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SHAKER_BINARY_DIR) / "preview_test_out" / name;
  fs::remove_all(p);
  return p;
}

const std::string kStyle = SHAKER_SOURCE_DIR "/styles/check-watch/default.style";

TEST(PreviewCommand, StyleFileIntoTheFrameLayout) {
  const fs::path dir = scratch("style") / "new" / "folder";  // created when missing
  const CommandRun r =
      run_shaker_merged("preview " + kStyle + " --out " + dir.string() +
                        " --size 160x96 --every 15 --cameras wide,close --validate");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1 motion(s)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("validation:"), std::string::npos) << r.output;
  // check-watch's base motion lasts 3 s: frames 0, 15, ..., 90 at 30 fps.
  for (const char* camera : {"wide", "close"}) {
    for (int f = 0; f <= 90; f += 15) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.png", f);
      EXPECT_TRUE(fs::exists(dir / camera / name)) << camera << "/" << name;
    }
    EXPECT_FALSE(fs::exists(dir / camera / "frame_000001.png"));
    EXPECT_TRUE(fs::exists(dir / camera / "contact.png"));
  }
  // Not a terminal: no bar, one line at each tenth of the 14 images (7 frames, 2 cameras).
  EXPECT_EQ(r.output.find("[###"), std::string::npos);
  EXPECT_NE(r.output.find("rendered 10% (2/14 images)\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rendered 50% (7/14 images)\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rendered 100% (14/14 images)\n"), std::string::npos) << r.output;
  size_t lines = 0;
  for (size_t at = r.output.find("rendered "); at != std::string::npos;
       at = r.output.find("rendered ", at + 1))
    ++lines;
  EXPECT_EQ(lines, 10u) << r.output;
}

TEST(PreviewCommand, GoalKeyedStylesAreSolvedBeforeTheyAreDrawn) {
  const std::string style = SHAKER_SOURCE_DIR "/tests/style/fixtures/point.style";
  const fs::path dir = scratch("goals");
  CommandRun r = run_shaker_merged("preview " + style + " --out " + dir.string() +
                                   " --size 96x64 --from 0.8 --to 0.8 --no-video");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "wide" / "frame_000024.png"));
  // An unmet goal is reported at its line before anything is written.
  std::ifstream in(style);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string near = "goal Head.eyes aim 0.2 1.2 0.45";
  text.replace(text.find(near), near.size(), "goal Head.eyes aim 0.2 1.2 -3");
  const fs::path far = scratch("goals-far.style");
  std::ofstream(far) << text;
  const fs::path out = scratch("goals-far");
  r = run_shaker_merged("preview " + far.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(far.string() + ":26:5: expected Head.eyes to aim within 0.1 degrees"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
}

TEST(PreviewCommand, BvhFilesOfOurHierarchyAndOfOthers) {
  const fs::path dir = scratch("bvh");
  fs::create_directories(dir);
  const std::string fixture = SHAKER_SOURCE_DIR "/tests/io/fixtures/cgspeed_small.bvh";
  // Our own hierarchy, as import-bvh exports it: read back with the "shaker" map.
  CommandRun r =
      run_shaker_merged("import-bvh " + fixture + " --out " + (dir / "ours.bvh").string());
  ASSERT_EQ(r.status, 0) << r.output;
  r = run_shaker_merged("preview " + (dir / "ours.bvh").string() + " --out " +
                        (dir / "ours").string() + " --size 64x48 --no-video");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("preview: 1 motion(s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("motion 'ours (shaker)'"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "ours" / "wide" / "frame_000000.png"));
  // Another skeleton goes through the importer's retargeting.
  r = run_shaker_merged("preview " + fixture + " --out " + (dir / "cgspeed").string() +
                        " --size 64x48 --no-video");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("motion 'cgspeed_small (cgspeed-motionbuilder)'"), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir / "cgspeed" / "wide" / "contact.png"));
  // A real capture, when the shared folder has it: one second of it, every 15th frame.
  const fs::path cmu = fs::path(SHAKER_SHARED_DIR) / "mocap" / "cmu" / "07_01.bvh";
  if (fs::exists(cmu)) {
    r = run_shaker_merged("preview " + cmu.string() + " --out " + (dir / "cmu").string() +
                          " --size 64x48 --no-video --every 15 --to 1");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("motion '07_01 (cgspeed-motionbuilder)'"), std::string::npos)
        << r.output;
    EXPECT_TRUE(fs::exists(dir / "cmu" / "wide" / "frame_000030.png"));
  }
  // A broken BVH is the reader's error, file:line:column, before anything is drawn.
  std::ofstream(dir / "broken.bvh") << "HIERARCHY\nROOT a\n{\n OFFSET 0 x 0\n";
  r = run_shaker_merged("preview " + (dir / "broken.bvh").string() + " --out " +
                        (dir / "broken").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("broken.bvh:4:11: expected a number (OFFSET y), found 'x'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "broken"));  // a failed run makes no folder
}

TEST(PreviewCommand, FixedCameraFromTheCommandLine) {
  const fs::path dir = scratch("fixed");
  CommandRun r =
      run_shaker_merged("preview demo --out " + dir.string() +
                        " --size 64x48 --every 60 --no-video --camera side:4,1.2,0.5:0,1,0:35");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "side" / "frame_000060.png"));
  EXPECT_FALSE(fs::exists(dir / "wide"));  // only the cameras asked for
  r = run_shaker_merged("preview demo --out " + dir.string() + " --camera side:4,1.2:0,1,0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("expects a point X,Y,Z, found '4,1.2'"), std::string::npos) << r.output;
  r = run_shaker_merged("preview demo --out " + dir.string() + " --camera side:0,1,0:0,1,0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("position and target must be finite and distinct"), std::string::npos)
      << r.output;
}

TEST(PreviewCommand, UnwritableOutputDirectoryFailsBeforeAnyWork) {
  const fs::path base = scratch("unwritable");
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  // The style file does not even exist: the directory is checked first.
  const CommandRun r =
      run_shaker_merged("preview no-such.style --out " + (base / "file" / "out").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot write to output directory"), std::string::npos) << r.output;
}

TEST(PreviewCommand, WindowWithoutADisplaySuggestsHeadless) {
  const CommandRun u = run_shaker_merged("preview demo --window", "env -u DISPLAY");
  EXPECT_EQ(u.status, 1);
  EXPECT_NE(u.output.find("DISPLAY is not set"), std::string::npos) << u.output;
  EXPECT_NE(u.output.find("--out DIR"), std::string::npos) << u.output;
}

TEST(PreviewCommand, NoVulkanDriverNamesThePackage) {
  // The loader told to look for drivers where there are none.
  const fs::path dir = scratch("nodriver");
  const CommandRun r = run_shaker_merged("preview demo --out " + dir.string(),
                                         "env VK_ICD_FILENAMES=/nonexistent.json "
                                         "VK_DRIVER_FILES=/nonexistent.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no Vulkan driver found: install the Debian package "
                          "'mesa-vulkan-drivers'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir));  // a failed run makes no folder
}

TEST(PreviewCommand, BadInputIsAClearError) {
  CommandRun r = run_shaker_merged("preview demo --out /tmp/x --window");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("exactly one of --out DIR"), std::string::npos) << r.output;
  r = run_shaker_merged("preview demo --otu /tmp/x");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("did you mean '--out'?"), std::string::npos) << r.output;
  r = run_shaker_merged("preview demo --out " + scratch("badcam").string() +
                        " --cameras wide,clsoe");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("did you mean 'close'?"), std::string::npos) << r.output;
  r = run_shaker_merged("preview demo --out " + scratch("badsize").string() + " --size 10x10");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("16..8192"), std::string::npos) << r.output;
  r = run_shaker_merged("preview notes.txt --out " + scratch("badext").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no such file"), std::string::npos) << r.output;
  const fs::path missing = scratch("missing");
  r = run_shaker_merged("preview missing.style --out " + missing.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("missing.style"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(missing));  // checked up front, never made
  // Every failure found late leaves no --out folder either (issue 10).
  for (const std::string& bad : {std::string("--size 0x0"), std::string("--every 0"),
                                 std::string("--from 2 --to 1"), std::string("--device nosuch")}) {
    r = run_shaker_merged("preview " + kStyle + " --no-video --out " + missing.string() + " " +
                          bad);
    EXPECT_EQ(r.status, 1) << bad;
    EXPECT_FALSE(fs::exists(missing)) << bad << " left " << missing;
  }
}

// A render killed with SIGTERM stops at the next frame and leaves nothing of its own (the folder
// it made included); the staging a dead process left is removed by the next render.
TEST(PreviewCommand, AKilledRenderLeavesNothingAndStaleStagingIsRemoved) {
  const fs::path dir = scratch("killed");
  const std::string staging = dir.string() + "/.shaker-staging-";
  // The shell starts the render, waits for its staging to appear, then sends SIGTERM.
  const CommandRun r = run_shaker_merged(
      "preview " + kStyle + " --out " + dir.string() +
          " --size 1280x720 --ground-truth --no-video & pid=$!; i=0; while [ $i -lt 600 ] && ! ls "
          "-d " +
          staging +
          "* >/dev/null 2>&1; do sleep 0.05; i=$((i+1)); done; kill -TERM $pid; wait $pid; "
          "echo status=$?",
      "exec 2>&1;");
  EXPECT_NE(r.output.find("interrupted by SIGTERM: nothing was written"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("status=1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "the killed render left " << dir;
  // Staging of a process that cannot exist (PIDs are below 2^22) goes at the next render.
  fs::create_directories(dir / ".shaker-staging-99999999-wide");
  std::ofstream(dir / ".shaker-write-test-99999999") << "x";
  const CommandRun ok = run_shaker_merged("preview " + kStyle + " --out " + dir.string() +
                                          " --size 64x48 --every 30 --no-video");
  ASSERT_EQ(ok.status, 0) << ok.output;
  EXPECT_FALSE(fs::exists(dir / ".shaker-staging-99999999-wide"));
  EXPECT_FALSE(fs::exists(dir / ".shaker-write-test-99999999"));
  EXPECT_TRUE(fs::exists(dir / "wide" / "contact.png"));
}

}  // namespace
