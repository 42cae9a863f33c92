// `shaker bench sandbox`: its line's fields in the order, a step count of 8 a frame
// (240 Hz at 30 fps), balls-at-a-box's triggers and re-synthesis counted, the stress variant's
// 10 throwing actors and 100 bodies, and bad usage refused.
#include <gtest/gtest.h>

#include <regex>

#include "run_command.h"

namespace shaker::test {
namespace {

const std::regex kLine(
    "sandbox: frames=([0-9]+) steps=([0-9]+) bodies=([0-9]+) triggers=([0-9]+) "
    "resyntheses=([0-9]+) ms=[0-9]+\\.[0-9] actors=([0-9]+) events=[0-9]+ failures=0 "
    "steps_per_s=[0-9]+ realtime=[0-9.]+\n");

TEST(BenchSandbox, PrintsFramesStepsBodiesAndTime) {
  const CommandResult r = run_shaker("bench sandbox");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_match(r.out, m, kLine)) << r.out;
  EXPECT_GT(std::stoi(m[1]), 30);
  EXPECT_EQ(std::stoi(m[2]), 8 * std::stoi(m[1]));
  // balls-at-a-box: a box and two balls; two grasps, two dodges and the head-shake fire, and the
  // head-shake re-synthesises the hero.
  EXPECT_EQ(std::stoi(m[3]), 3);
  EXPECT_EQ(std::stoi(m[4]), 5);
  EXPECT_EQ(std::stoi(m[5]), 1);
  EXPECT_EQ(std::stoi(m[6]), 1);
}

TEST(BenchSandbox, TheStressVariantHasTenCopiesAndAHundredBodies) {
  const CommandResult r = run_shaker("bench sandbox --stress");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_match(r.out, m, kLine)) << r.out;
  EXPECT_EQ(std::stoi(m[3]), 100);
  EXPECT_EQ(std::stoi(m[6]), 10);
}

TEST(BenchSandbox, BadUsageIsRefused) {
  const CommandResult r = run_shaker("bench sandbox --strss");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("usage: shaker bench sandbox [--stress] [--scene FILE]"), std::string::npos);
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace shaker::test
