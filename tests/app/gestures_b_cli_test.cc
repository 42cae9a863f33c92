// `shaker describe`, `shaker list` and `shaker act` for issue 12's part B: head-shake,
// relief-wipe, sigh, motionless and rest, as a user runs them.
#include <gtest/gtest.h>

#include "cli_files.h"
#include "run_command.h"

namespace shaker::test {
namespace {

TEST(GesturesBCli, DescribeShowsTheGoalsAndTolerances) {
  struct Expected {
    const char* model;
    std::vector<std::string> lines;
  };
  const Expected models[] = {
      {"head-shake",
       {"key-times: start shake stop end (achieve-goal shake, release-goal stop)",
        "  repetitions  scalar  range 1..6, outside: clamp  default 2 (style)",
        "  eyes-turned  at shake, within 10 mm", "styles: default dejected disbelief no"}},
      {"relief-wipe",
       {"key-times: start brow wiped end (achieve-goal brow, release-goal wiped)",
        "  hand  enumeration  range left|right, outside: clamp  default right (model)",
        "  hand-at-brow  at brow, within 10 mm", "styles: default"}},
      {"sigh",
       {"key-times: start inhale exhale recover end (achieve-goal inhale, release-goal recover)",
        "  hold-duration  duration (s)  range 0..10 s, outside: clamp  default 0.5 (style)",
        "  head-raised  at inhale, within 10 mm", "styles: default"}},
      {"motionless",
       {"key-times: start still end (achieve-goal still, release-goal end)",
        "  duration  duration (s)  range 0..600 s, outside: clamp  default 1 (style)",
        "  Head.eyes held  at end, within 1 mm", "  L_Foot.ball held  at end, within 1 mm",
        "  R_Foot.ball held  at end, within 1 mm",
        "transition in: duration constant, geometry pose-to-pose"}},
      {"rest",
       {"key-times: start rest end (achieve-goal rest, release-goal end)",
        "  duration  duration (s)  range 0.1..10 s, outside: clamp",
        "  hold-duration  duration (s)  range 0..600 s, outside: clamp  default 0.5 (style)",
        "  Head.eyes at rest  at rest, within 10 mm",
        "  L_Hand.palm at rest  at rest, within 10 mm",
        "  R_Foot.ball at rest  at rest, within 10 mm", "transition in: duration constant"}},
  };
  for (const Expected& e : models) {
    const CommandResult r = run_shaker(std::string("describe ") + e.model);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const std::string& line : e.lines)
      EXPECT_TRUE(has(r.out, line)) << e.model << ": " << line;
  }
  const CommandResult list = run_shaker("list");
  ASSERT_EQ(list.status, 0) << list.err;
  EXPECT_TRUE(has(list.out, "head-shake: default dejected disbelief no\n"));
  EXPECT_TRUE(has(list.out, "motionless: default\n"));
  EXPECT_TRUE(has(list.out, "rest: default\n"));
}

TEST(GesturesBCli, ActPerformsEachAndRefusesBadValues) {
  for (const char* words : {"head-shake --style dejected repetitions=3", "relief-wipe hand=left",
                            "sigh hold-duration=1", "motionless duration=0.5",
                            "foot-shuffle turn=30 then rest then motionless"}) {
    const CommandResult r = run_shaker(std::string("act ") + words + " --no-render");
    EXPECT_EQ(r.status, 0) << words << ": " << r.err;
    EXPECT_TRUE(has(r.out, "limit_violations=0")) << r.out;
  }
  const std::pair<const char*, const char*> bad[] = {
      {"head-shake repetitions=2.5",
       "parameter 'repetitions' = 2.5 is not a whole number of cycles"},
      {"head-shake --style sad", "motion model 'head-shake' has no style 'sad'"},
      {"rest duration=abc", "parameter 'duration': expected a duration in seconds, found 'abc'"},
      {"relief-wipe hand=middle", "'middle'"},
      {"motionless hold=2", "motion model 'motionless' has no parameter 'hold'"},
  };
  for (const auto& [words, message] : bad) {
    const CommandResult r = run_shaker(std::string("act ") + words + " --no-render");
    EXPECT_NE(r.status, 0) << words;
    EXPECT_TRUE(has(r.err, message)) << words << ": " << r.err;
    EXPECT_EQ(r.out, "") << words;
  }
}

}  // namespace
}  // namespace shaker::test
