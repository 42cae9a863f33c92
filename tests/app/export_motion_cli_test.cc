// shaker export-motion end to end: the files and the report, our own BVH hierarchy as input,
// the same bytes on every run, and every refusal (a clear message, exit status 1, nothing
// written: not even a temporary file).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_files.h"
#include "run_command.h"

namespace shaker::test {
namespace {

const std::string kFixture =
    std::string(SHAKER_SOURCE_DIR) + "/tests/io/fixtures/cgspeed_small.bvh";

std::string scratch(const std::string& name) { return scratch_folder("export_motion_cli", name); }

TEST(ExportMotionCli, WritesTheTrajectoryTheSidecarTheContactsAndTheModel) {
  const std::string dir = scratch("csv");
  const CommandResult r = run_shaker("export-motion " + kFixture + " --out " + dir +
                                     "/m.csv --velocities --mjcf " + dir + "/h.xml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "joint map: cgspeed-motionbuilder (recognised)")) << r.out;
  EXPECT_TRUE(has(r.out, "frames: 2 at 120.00048 fps; qpos 58 values, qvel 49 (28 MuJoCo joints)"))
      << r.out;
  EXPECT_TRUE(has(r.out, "wrote " + dir + "/m.contacts.csv")) << r.out;
  EXPECT_EQ(files_in(dir),
            (std::vector<std::string>{"h.xml", "m.contacts.csv", "m.csv", "m.json", "m.qvel.csv"}));
  const std::string csv = slurp(dir + "/m.csv");
  EXPECT_EQ(csv.rfind("time,Waist.x,Waist.y,Waist.z,Waist.qw,Waist.qx,Waist.qy,Waist.qz,"
                      "Abdomen.qw,",
                      0),
            0u)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // the header and two frames
  EXPECT_TRUE(has(slurp(dir + "/m.qvel.csv"), "time,Waist.vx,")) << slurp(dir + "/m.qvel.csv");
  EXPECT_EQ(slurp(dir + "/m.contacts.csv")
                .rfind("frame,time,L_Foot.heel,L_Foot.ball,R_Foot.heel,R_Foot.ball\n0,0,", 0),
            0u);
  EXPECT_TRUE(has(slurp(dir + "/m.json"), "\"qvel\": {\"file\": \"m.qvel.csv\""));
  // --mjcf writes what export-mjcf writes.
  ASSERT_EQ(run_shaker("export-mjcf --out " + dir + "/ref.xml").status, 0);
  EXPECT_EQ(slurp(dir + "/h.xml"), slurp(dir + "/ref.xml"));
}

TEST(ExportMotionCli, TheSameInputGivesTheSameBytes) {
  const std::string a = scratch("same_a"), b = scratch("same_b");
  for (const std::string& dir : {a, b})
    ASSERT_EQ(
        run_shaker("export-motion " + kFixture + " --fps 50 --velocities --out " + dir + "/m.npy")
            .status,
        0);
  EXPECT_EQ(files_in(a),
            (std::vector<std::string>{"m.contacts.csv", "m.json", "m.npy", "m.qvel.npy"}));
  for (const std::string& f : files_in(a)) {
    EXPECT_FALSE(slurp(a + "/" + f).empty()) << f;
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
  }
  EXPECT_TRUE(has(slurp(a + "/m.json"), "\"fps\": 50,"));
}

// Our own hierarchy, as import-bvh --out (and the final-cuts of our commands) write it.
TEST(ExportMotionCli, ReadsOurOwnBvh) {
  const std::string dir = scratch("ours");
  ASSERT_EQ(run_shaker("import-bvh " + kFixture + " --out " + dir + "/ours.bvh").status, 0);
  const CommandResult r = run_shaker("export-motion " + dir + "/ours.bvh --out " + dir + "/o.npy");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "joint map: shaker (recognised)")) << r.out;
  EXPECT_TRUE(has(r.out, "frames: 2 at 120.00048 fps")) << r.out;
}

TEST(ExportMotionCli, BadInputIsAClearErrorAndWritesNothing) {
  const std::string dir = scratch("bad");
  const std::string in = scratch("bad_in");
  std::ofstream(in + "/broken.bvh") << "HIERARCHY\nROOT a\n{\n OFFSET 0 x 0\n";
  struct Case {
    std::string args, message;
  };
  const std::string out = " --out " + dir + "/m.npy";
  const std::vector<Case> cases = {
      {in + "/broken.bvh" + out, in + "/broken.bvh:4:11: expected a number (OFFSET y), found 'x'"},
      {in + "/missing.bvh" + out, "missing.bvh"},
      {kFixture + " --out " + dir + "/m.txt",
       "--out must name a file ending in .csv or .npy, got '" + dir + "/m.txt'"},
      {kFixture + out + " --mjcf " + dir + "/h.mjcf",
       "--mjcf must name a file ending in .xml, got '" + dir + "/h.mjcf'"},
      {kFixture + out + " --fps 0", "--fps expects a frame rate in fps (0 < N <= 10000), got '0'"},
      {kFixture + out + " --source-fps fast", "--source-fps expects a frame rate in fps"},
      {kFixture + out + " --velocitie",
       "unknown option '--velocitie', did you mean '--velocities'?"},
      {kFixture, "usage: shaker export-motion FILE.bvh --out X.csv|X.npy"},
      {kFixture + " --out " + dir + "/no/such/m.npy",
       "cannot write '" + dir + "/no/such/m.npy': no folder '" + dir + "/no/such'"},
      {kFixture + out + " --map " + in + "/none.map", "none.map"},
      {kFixture + " " + kFixture + out, "unexpected argument"},
      {kFixture + out + " --fps", "option --fps needs a value"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_shaker("export-motion " + c.args);
    EXPECT_EQ(r.status, 1) << c.args;
    EXPECT_TRUE(has(r.err, c.message)) << c.args << "\n" << r.err;
    EXPECT_TRUE(files_in(dir).empty()) << c.args;
  }
}

TEST(ExportMotionCli, AnOutputThatIsAFolderIsRefusedBeforeAnythingIsWritten) {
  const std::string dir = scratch("folder");
  std::filesystem::create_directories(dir + "/m.json");
  const CommandResult c = run_shaker("export-motion " + kFixture + " --out " + dir + "/m.npy");
  EXPECT_EQ(c.status, 1);
  EXPECT_TRUE(has(c.err, "cannot write '" + dir + "/m.json': it is a folder")) << c.err;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"m.json"});
}

// The fixture's two frames at 120.00048 fps (Frame Time .0083333) resampled to 120 fps: one.
TEST(BenchExportMotionCli, PrintsFramesAndMilliseconds) {
  const CommandResult r = run_shaker("bench export-motion " + kFixture);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("export-motion: frames=1 ms=", 0), 0u) << r.out;
  EXPECT_TRUE(has(r.out, " import_ms=")) << r.out;
  EXPECT_EQ(run_shaker("bench export-motion").status, 1);
}

}  // namespace
}  // namespace shaker::test
