// `shaker validate FILE...` as a user runs it, and the rule that styles live under
// styles/<motion-model>/.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "run_command.h"
#include "style_test_util.h"

namespace shaker {
namespace {

using CommandRun = shaker::test::MergedResult;
using shaker::test::run_shaker_merged;

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = SHAKER_BINARY_DIR "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ValidateCommand, ReportsOkPerFileAndEveryErrorWithItsLocation) {
  const std::string good = SHAKER_SOURCE_DIR "/styles/check-watch/default.style";
  auto t = testing::small_style();
  t[10] = "    L_Bicap 0 0 90";
  const std::string bad = write_file("validate_command_bad.style", testing::join(t));
  CommandRun r = run_shaker_merged("validate " + good);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, good + ": ok (1 base motion)\n");
  r = run_shaker_merged("validate " + good + " " + bad);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.output, good + ": ok (1 base motion)\n" + bad +
                          ":11:5: expected a bodypart name or 'end', found 'L_Bicap', did you mean "
                          "'L_Bicep'?\n");
  r = run_shaker_merged("validate " + std::string(SHAKER_BINARY_DIR) + "/no-such.style");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.output,
            std::string(SHAKER_BINARY_DIR) +
                "/no-such.style: cannot open the style file (No such file or directory)\n");
  r = run_shaker_merged("validate");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("expected one or more .style or .toml (scene) files"), std::string::npos);
  r = run_shaker_merged("validate --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output.rfind("usage: shaker validate FILE...", 0), 0u);
  std::remove(bad.c_str());
}

TEST(ValidateCommand, SolvesTheKeysGoalsAndReportsAnUnmetOneAtItsLine) {
  const std::string good = SHAKER_SOURCE_DIR "/tests/style/fixtures/point.style";
  CommandRun r = run_shaker_merged("validate " + good);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, good + ": ok (1 base motion, 2 goals met)\n");
  std::ifstream in(good);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string near = "goal L_Hand.palm 0.2 1.2 0.45";
  text.replace(text.find(near), near.size(), "goal L_Hand.palm 0.2 1.2 1.45");
  const std::string far = write_file("validate_command_far.style", text);
  r = run_shaker_merged("validate " + far);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.output.rfind(far + ":25:5: expected L_Hand.palm within 1 mm of its target (0.200, "
                                 "1.200, 1.450), found it ",
                           0),
            0u)
      << r.output;
  EXPECT_NE(r.output.find(" mm away (moving L_Forearm, L_Bicep, L_Shoulder, Chest, Abdomen)\n"),
            std::string::npos)
      << r.output;
  std::remove(far.c_str());
}

TEST(ShippedStyles, EachLivesUnderItsMotionModelAndValidates) {
  namespace fs = std::filesystem;
  int count = 0;
  for (const auto& e : fs::recursive_directory_iterator(SHAKER_SOURCE_DIR "/styles")) {
    if (e.path().extension() != ".style") continue;
    ++count;
    const Style s = load_style(e.path().string(), humanoid());
    EXPECT_EQ(e.path().parent_path().filename().string(), s.motion_model) << e.path();
    EXPECT_EQ(e.path().parent_path().parent_path().filename().string(), "styles") << e.path();
  }
  EXPECT_GE(count, 1);
}

}  // namespace
}  // namespace shaker
