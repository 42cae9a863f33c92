// shaker import-bvh and export-mjcf end to end: the report, the options, and every refusal
// (clear message, exit status 1, no output file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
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

TEST(ImportBvhCli, SourceFpsOverridesTheHeaderAndResampleChangesTheOutputRate) {
  const CommandResult r = run_shaker("import-bvh " + kFixture + " --source-fps 30");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "source: 3 frames at 30.000 fps (--source-fps)")) << r.out;
  EXPECT_TRUE(has(r.out, "output: 2 frames at 30.000 fps")) << r.out;
  const CommandResult s = run_shaker("import-bvh " + kFixture + " --source-fps 30 --resample 60");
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
  // A comment first (where it came from; CMU's acknowledgement, the file having CMU's cgspeed
  // skeleton), then the style.
  EXPECT_EQ(text.rfind("# Imported by shaker import-bvh from cgspeed_small.bvh (joint map "
                       "cgspeed-motionbuilder).\n# The data used in this project was obtained "
                       "from mocap.cs.cmu.edu.\n",
                       0),
            0u)
      << text;
  EXPECT_TRUE(has(text, "(docs/style-format.md).\n\nstyle cgspeed_small\n")) << text;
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
  // The releases it ramped and left out, per foot and pass.
  const std::regex ramps(
      "  --clean ramped releases: L_Foot [0-9]+ eased, [0-9]+ left out \\(capture's [0-9]+, "
      "[0-9]+; result's [0-9]+, [0-9]+\\); R_Foot [0-9]+ eased, [0-9]+ left out \\(capture's "
      "[0-9]+, [0-9]+; result's [0-9]+, [0-9]+\\)\n");
  EXPECT_TRUE(std::regex_search(r.out, ramps)) << r.out;
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex("  --clean floor lift: [0-9]+ stretches lifted, [0-9]+ left as they were "
                        "\\(a lift popped\\); [0-9]+ frames sunk over 1 mm; deepest "
                        "[0-9]+\\.[0-9] -> [0-9]+\\.[0-9] mm\n")))
      << r.out;
  // The pop repair: windows kept of those tried (eased, re-solved, smoothed), handles repaired of
  // those over their uncleaned pop ratio, the largest rise and the skate before and after it.
  EXPECT_TRUE(std::regex_search(
      r.out,
      std::regex(
          "  --clean pop repair: [0-9]+ of [0-9]+ eased windows kept, [0-9]+ of "
          "[0-9]+ re-solved and [0-9]+ of [0-9]+ smoothed with the pins held; [0-9]+ of [0-9]+ "
          "handles over their uncleaned pop ratio repaired; largest rise "
          "[0-9]+\\.[0-9]{3} -> [0-9]+\\.[0-9]{3}; skate [0-9]+\\.[0-9]{3} -> "
          "[0-9]+\\.[0-9]{3} mm\n")))
      << r.out;
  // Skate (mean, p95) on each motion's own contacts, as the quality line after it says.
  const std::string skate = "foot skate on each motion's own contacts (mean, p95): ";
  const size_t at = r.out.find(skate);
  ASSERT_NE(at, std::string::npos) << r.out;
  const size_t after_at = r.out.find(" mm per planted frame before; ", at);
  ASSERT_NE(after_at, std::string::npos) << r.out;
  const double before = std::stod(r.out.substr(at + skate.size()));
  const double after = std::stod(r.out.substr(after_at + 30));
  EXPECT_GT(before, 1.0) << r.out;
  EXPECT_LT(after, 0.5) << r.out;
  EXPECT_TRUE(has(r.out,
                  "  quality before --clean: goal_error_mm=none goal_error_deg=none "
                  "skate_mm="))
      << r.out;
  const size_t q = r.out.find("  quality after --clean: ");
  ASSERT_NE(q, std::string::npos) << r.out;
  const std::string line = r.out.substr(q, r.out.find('\n', q) - q);
  EXPECT_TRUE(has(line, " limit_violations=0 ")) << line;
  const size_t pen = line.find("penetration_mm=");
  ASSERT_NE(pen, std::string::npos) << line;
  EXPECT_LT(std::stod(line.substr(pen + 15)), 5.0) << line;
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

// A kneeling subject (49_02 at 30 fps) sinks 68.5 mm into the floor in the capture: --clean's
// floor lift says what it lifted, and the result rests on the floor.
TEST(ImportBvhCli, CleanReportsTheFloorLift) {
  const std::string trial = std::string(SHAKER_SHARED_DIR) + "/mocap/cmu/49_02.bvh";
  if (!std::filesystem::exists(trial)) GTEST_SKIP() << trial << " is absent";
  const std::string dir = scratch("floor-lift");
  const CommandResult r =
      run_shaker("import-bvh " + trial + " --resample 30 --clean --out " + dir + "/kneel.style");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m,
      std::regex("--clean floor lift: ([0-9]+) stretches lifted, ([0-9]+) left as they were "
                 "\\(a lift popped\\); ([0-9]+) frames sunk over 1 mm; deepest ([0-9.]+) -> "
                 "([0-9.]+) mm")))
      << r.out;
  EXPECT_GE(std::stoi(m[1]), 1) << r.out;
  EXPECT_GT(std::stoi(m[3]), 0) << r.out;
  EXPECT_GT(std::stod(m[4]), 60.0) << r.out;
  EXPECT_LT(std::stod(m[5]), 1.0) << r.out;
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

// A segment of a real trial as one of a motion model's base motions.
TEST(ImportBvhCli, ASegmentOfATrialBecomesAStyleOfTheMotionModel) {
  const std::string trial = std::string(SHAKER_SHARED_DIR) + "/mocap/cmu/02_06.bvh";
  if (!std::filesystem::exists(trial)) GTEST_SKIP() << trial << " is absent";
  const std::string dir = scratch("segment");
  const CommandResult r = run_shaker("import-bvh " + trial +
                                     " --from 1 --to 2.5 --resample 30 --motion-model pick-up "
                                     "--out " +
                                     dir + "/pick.style");
  ASSERT_EQ(r.status, 0) << r.err;
  // Source frame 0 is the T-pose the importer drops, so the 30 fps output samples source times
  // 1/120 s + k/30 s: 45 of them lie between 1 and 2.5 s.
  EXPECT_TRUE(has(r.out, "  output: 45 frames at 30.000 fps\n")) << r.out;
  EXPECT_TRUE(has(r.out,
                  "  segment: seconds 1.0000 to 2.5000 of the source, 45 frames from time "
                  "0\n"))
      << r.out;
  const std::string text = slurp(dir + "/pick.style");
  EXPECT_EQ(text.rfind("# Imported by shaker import-bvh from 02_06.bvh (joint map "
                       "cgspeed-motionbuilder),\n"
                       "# seconds 1 to 2.5 of the source.\n"
                       "# The data used in this project was obtained from mocap.cs.cmu.edu.\n"
                       "# The database was created with funding from NSF EIA-0196217.\n"
                       "#\n"
                       "# The key-times (start end) are spread evenly over the motion: annotate "
                       "them,\n"
                       "# moving each to the time its event happens (docs/style-format.md).\n"
                       "\n"
                       "style bvh_02_06\nmotion-model pick-up\n",
                       0),
            0u)
      << text.substr(0, 600);
  EXPECT_TRUE(has(text, "  key-times start 0 end 1.4666666666666666\n")) << text.substr(0, 800);
  const CommandResult v = run_shaker("validate " + dir + "/pick.style");
  EXPECT_EQ(v.status, 0) << v.out << v.err;
  // The segment is checked against the trial before any work, naming the legal range.
  CommandResult bad =
      run_shaker("import-bvh " + trial + " --from 1 --to 99 --out " + dir + "/late.style");
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(has(bad.err, "expected --to within the trial (" + trial + " runs 0 to ")) << bad.err;
  EXPECT_TRUE(has(bad.err, " s at 120.000 fps), got 99\n")) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/late.style"));
}

TEST(ImportBvhCli, BadSegmentsAndMotionModelsAreRefusedUpFront) {
  const std::string dir = scratch("bad-segment");
  const std::string out = " --out " + dir + "/x.style";
  const std::pair<const char*, const char*> cases[] = {
      {" --from 2 --to 1", "expected --from before --to, got --from 2 --to 1"},
      {" --from 1 --to 1", "expected --from before --to, got --from 1 --to 1"},
      {" --from soon", "--from expects seconds of the source (a number >= 0), got 'soon'"},
      {" --to -0.5", "--to expects seconds of the source (a number >= 0), got '-0.5'"},
      {" --to nan", "--to expects seconds of the source (a number >= 0), got 'nan'"},
      {" --from 1", "expected --from within the trial"},
      {" --from 0.01", "expected a segment of at least two frames, found 1"},
      {" --motion-model 9lives", "expected a motion-model name"},
      {" --form 1", "unknown option '--form', did you mean '--from'?"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = run_shaker("import-bvh " + kFixture + args + out);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_TRUE(has(r.err, message)) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.style")) << args;
  }
  const CommandResult r = run_shaker("import-bvh " + kFixture + " --motion-model reach");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "--motion-model names the motion model of a style: give --out X.style"))
      << r.err;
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
  r = run_shaker("import-bvh " + kFixture + " --source-fps -2");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "--source-fps expects a frame rate in fps")) << r.err;
  // export-motion's --fps resamples; import-bvh's once overrode the header: named, refused.
  r = run_shaker("import-bvh " + kFixture + " --fps 30 --out " + dir + "/x.bvh");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "import-bvh has no --fps: --source-fps N says the source runs at N fps"))
      << r.err;
  EXPECT_TRUE(has(r.err, "--resample N resamples the output to N fps")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.bvh"));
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

// A trial of one frame makes no style: the message names the file (issue 10: it did not).
TEST(ImportBvhCli, AOneFrameTrialIsRefusedAsAStyleWithItsFileName) {
  const std::string dir = scratch("one_frame");
  const std::string text = slurp(kFixture);
  const size_t motion = text.find("MOTION");
  ASSERT_NE(motion, std::string::npos);
  const size_t time = text.find("Frame Time", motion);
  const size_t first = text.find('\n', time) + 1;
  const size_t end = text.find('\n', first) + 1;
  std::ofstream(dir + "/one.bvh") << text.substr(0, motion) << "MOTION\nFrames: 1\n"
                                  << text.substr(time, end - time);
  const CommandResult r = run_shaker("import-bvh " + dir + "/one.bvh --out " + dir + "/one.style");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, dir + "/one.bvh: imported style: expected at least two frames, found 1"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/one.style"));
}

// One rule for every command's --out (issue 10): missing folders are made; a failure leaves
// none of them; an empty --out, a directory as input, are refused with what they are.
TEST(ImportBvhCli, OutputFoldersAreMadeAndRemovedAgainOnFailure) {
  const std::string dir = scratch("folders");
  CommandResult r = run_shaker("import-bvh " + kFixture + " --out " + dir + "/a/b/x.bvh");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/a/b/x.bvh"));
  r = run_shaker("import-bvh " + kFixture + " --resample 2000 --out " + dir + "/c/d/x.style");
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(std::filesystem::exists(dir + "/c")) << "a failed command left its folder";
  r = run_shaker("import-bvh " + kFixture + " --out ''");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "option --out needs a value, got an empty one")) << r.err;
  r = run_shaker("import-bvh " + dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, dir + ": is a directory; expected a BVH file")) << r.err;
  r = run_shaker("import-bvh " + dir + "/missing.bvh");
  EXPECT_TRUE(has(r.err, "missing.bvh: cannot open the BVH file (No such file or directory)"))
      << r.err;
}

TEST(BenchCli, WithoutABenchmarkListsThemAndSucceeds) {
  const CommandResult r = run_shaker("bench");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "usage: shaker bench WHAT")) << r.out;
  EXPECT_TRUE(has(r.out, "scene")) << r.out;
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
  const std::string xml = slurp(dir + "/h.xml");
  EXPECT_TRUE(has(xml, "<mujoco"));
  // Numbers in their shortest round-trip form: the Abdomen 0.1 m above the Waist, not
  // 0.10000000000000001.
  EXPECT_TRUE(has(xml, "<body name=\"Abdomen\" pos=\"0 0.1 0\">")) << xml.substr(0, 600);
  EXPECT_TRUE(has(xml, "<inertial pos=\"0 -0.03 0\" mass=\"10.65\"")) << xml.substr(0, 600);
  EXPECT_FALSE(has(xml, "0.029999999999999999")) << xml.substr(0, 600);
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
