// shaker import-bvh and export-mjcf end to end: the report, the options, and every refusal
// (clear message, exit status 1, no output file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_files.h"
#include "run_command.h"

namespace shaker::test {
namespace {

const std::string kFixture =
    std::string(SHAKER_SOURCE_DIR) + "/tests/io/fixtures/cgspeed_small.bvh";

// A fresh scratch folder for one test's files.
std::string scratch(const std::string& name) { return scratch_folder("io_cli", name); }

TEST(ImportBvhCli, ReportsTheRecognisedMapTheDroppedTPoseAndTheClamping) {
  const CommandResult r = run_shaker("import-bvh " + kFixture);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "joint map: cgspeed-motionbuilder (recognised)")) << r.out;
  EXPECT_TRUE(has(r.out,
                  "source: 3 frames at 120.000 fps (Frame Time), synthetic T-pose frame 0 "
                  "dropped"))
      << r.out;
  EXPECT_TRUE(has(r.out, "output: 2 frames at 120.000 fps")) << r.out;
  EXPECT_TRUE(has(r.out, "clamped to joint limits: ")) << r.out;
}

TEST(ImportBvhCli, FpsOverridesTheHeaderAndResampleChangesTheOutputRate) {
  const CommandResult r = run_shaker("import-bvh " + kFixture + " --fps 30");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "source: 3 frames at 30.000 fps (--fps)")) << r.out;
  EXPECT_TRUE(has(r.out, "output: 2 frames at 30.000 fps")) << r.out;
  const CommandResult s = run_shaker("import-bvh " + kFixture + " --fps 30 --resample 60");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_TRUE(has(s.out, "output: 3 frames at 60.000 fps")) << s.out;
}

TEST(ImportBvhCli, WritesOurBvhWhichImportsBackWithOurMap) {
  const std::string dir = scratch("bvh");
  const CommandResult r = run_shaker("import-bvh " + kFixture + " --out " + dir + "/ours.bvh");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "wrote " + dir + "/ours.bvh"));
  EXPECT_TRUE(has(slurp(dir + "/ours.bvh"), "ROOT Waist"));
  const CommandResult back = run_shaker("import-bvh " + dir + "/ours.bvh");
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_TRUE(has(back.out, "joint map: shaker (recognised)")) << back.out;
  EXPECT_TRUE(has(back.out, "source: 2 frames")) << back.out;
}

TEST(ImportBvhCli, UserMapFile) {
  const std::string dir = scratch("map");
  // The fixture's own joints under a map of the user's, with a typo on line 3.
  std::ofstream(dir + "/rig.map") << "name my-rig\nWaist Hips\nL_Thigh LeftUpLge\n";
  const CommandResult bad = run_shaker("import-bvh " + kFixture + " --map " + dir + "/rig.map");
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(has(bad.err, dir + "/rig.map:3:9: bodypart L_Thigh: the BVH file has no joint "
                                 "'LeftUpLge', did you mean 'LeftUpLeg'?"))
      << bad.err;
  std::ofstream(dir + "/rig.map") << "name my-rig\n"
                                  << "Waist Hips\nL_Thigh LeftUpLeg\nL_Shin LeftLeg\n"
                                  << "L_Foot LeftFoot\nR_Thigh RightUpLeg\nR_Shin RightLeg\n"
                                  << "R_Foot RightFoot\n";
  const CommandResult r = run_shaker("import-bvh " + kFixture + " --map " + dir + "/rig.map");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "joint map: my-rig (map file)")) << r.out;
}

TEST(ImportBvhCli, WritesAStyleThatValidates) {
  const std::string dir = scratch("style");
  const CommandResult r = run_shaker("import-bvh " + kFixture + " --out " + dir + "/take.style");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "wrote " + dir + "/take.style")) << r.out;
  const std::string text = slurp(dir + "/take.style");
  EXPECT_EQ(text.rfind("style cgspeed_small\n", 0), 0u) << text;
  EXPECT_TRUE(has(text, "motion-model imported\n"));
  EXPECT_TRUE(has(text, "  key-times start 0 end 0.0083333\n")) << text;
  const CommandResult v = run_shaker("validate " + dir + "/take.style");
  EXPECT_EQ(v.status, 0) << v.out << v.err;
  EXPECT_TRUE(has(v.out, "take.style: ok (1 base motion)")) << v.out;
}

// A real walk when the shared folder has it: the plants pinned, the report's skate figures,
// and the style of the cleaned motion valid with the footsteps the report lists.
TEST(ImportBvhCli, CleanPinsThePlantsOfARealWalk) {
  const std::string walk = std::string(SHAKER_SHARED_DIR) + "/mocap/cmu/07_01.bvh";
  if (!std::filesystem::exists(walk)) GTEST_SKIP() << walk << " is absent";
  const std::string dir = scratch("clean");
  const CommandResult r =
      run_shaker("import-bvh " + walk + " --resample 30 --clean --out " + dir + "/walk.style");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, " unsolved, worst residual ")) << r.out;
  const size_t at = r.out.find("mm per planted frame before, ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double after = std::stod(r.out.substr(at + 29));
  EXPECT_LT(after, 1.0) << r.out;
  EXPECT_TRUE(has(r.out, "    footstep L_Foot lift-off ")) << r.out;
  const std::string text = slurp(dir + "/walk.style");
  EXPECT_TRUE(has(text, "  footstep L_Foot lift-off ")) << text;
  EXPECT_TRUE(has(text, "  footstep R_Foot lift-off ")) << text;
  const CommandResult v = run_shaker("validate " + dir + "/walk.style");
  EXPECT_EQ(v.status, 0) << v.out << v.err;
  // Both feet planted, so no foot is reported unplanted; the rest alignment is reported.
  EXPECT_FALSE(has(r.out, "could not plant")) << r.out;
  EXPECT_TRUE(has(r.out, "  rest alignment: largest residual ")) << r.out;
}

// --clean says which foot it could not plant: the fixture's two frames plant neither.
TEST(ImportBvhCli, CleanReportsEachFootItCouldNotPlant) {
  const CommandResult r = run_shaker("import-bvh " + kFixture + " --clean");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "  --clean could not plant L_Foot: the motion never plants it\n"))
      << r.out;
  EXPECT_TRUE(has(r.out, "  --clean could not plant R_Foot: the motion never plants it\n"))
      << r.out;
}

TEST(ImportBvhCli, BadInputIsAClearErrorAndWritesNothing) {
  const std::string dir = scratch("bad");
  std::ofstream(dir + "/broken.bvh") << "HIERARCHY\nROOT a\n{\n OFFSET 0 x 0\n";
  CommandResult r = run_shaker("import-bvh " + dir + "/broken.bvh --out " + dir + "/x.bvh");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, dir + "/broken.bvh:4:11: expected a number (OFFSET y), found 'x'"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.bvh"));
  r = run_shaker("import-bvh " + kFixture + " --resampel 30");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "unknown option '--resampel', did you mean '--resample'?")) << r.err;
  r = run_shaker("import-bvh " + kFixture + " --fps -2");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "--fps expects a frame rate in fps")) << r.err;
  r = run_shaker("import-bvh " + kFixture + " --out " + dir + "/x.txt");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "--out must end in .bvh or .style")) << r.err;
  // A style needs a frame rate it can hold (at most 1000 fps): refused, nothing written.
  r = run_shaker("import-bvh " + kFixture + " --resample 2000 --out " + dir + "/x.style");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "at most 1000 frames per second, found 2000")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.style"));
  r = run_shaker("import-bvh " + dir + "/missing.bvh");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "missing.bvh")) << r.err;
  r = run_shaker("import-bvh");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.err, "usage: shaker import-bvh FILE")) << r.err;
}

TEST(BenchImportBvhCli, PrintsFramesAndMilliseconds) {
  const CommandResult r = run_shaker("bench import-bvh " + kFixture);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("import-bvh: frames=3 ms=", 0), 0u) << r.out;
  EXPECT_TRUE(has(r.out, " cpu_ms=")) << r.out;
  EXPECT_EQ(run_shaker("bench import-bvh").status, 1);
}

TEST(ExportMjcfCli, WritesTheHumanoidAndRefusesBadArguments) {
  const std::string dir = scratch("mjcf");
  CommandResult r = run_shaker("export-mjcf --out " + dir + "/h.xml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "export-mjcf: humanoid (21 bodies, 49 DOFs")) << r.out;
  EXPECT_TRUE(has(slurp(dir + "/h.xml"), "<mujoco"));
  r = run_shaker("export-mjcf");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "usage: shaker export-mjcf [CHARACTER] --out FILE")) << r.err;
  r = run_shaker("export-mjcf robot --out " + dir + "/r.xml");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "unknown character 'robot'")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/r.xml"));
}

}  // namespace
}  // namespace shaker::test
