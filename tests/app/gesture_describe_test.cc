// `shaker describe`, `shaker list` and `shaker act` for the gestures of the gesture table
// (motion/gesture_model.h), as a user runs them.
#include <gtest/gtest.h>

#include "run_command.h"

namespace shaker::test {
namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(GestureDescribe, ListsEachGesturesParametersGoalsAndTolerances) {
  struct Expected {
    const char* model;
    std::vector<std::string> lines;
  };
  const Expected expected[] = {
      {"ah-ha",
       {"key-times: start up down end (achieve-goal up, release-goal down)",
        "  hand  enumeration  range left|right, outside: clamp  default right (model)",
        "  hold-duration  duration (s)  range 0..10 s, outside: clamp  default 0.6 (style)",
        "  fingertip  at up, within 10 mm"}},
      {"arms-akimbo",
       {"key-times: start fold unfold end (achieve-goal fold, release-goal unfold)",
        "  hold-duration  duration (s)  range 0..20 s, outside: clamp  default 2.4 (style)",
        "  left-hand-tucked  at fold, within 10 mm", "  right-hand-tucked  at fold, within 10 mm"}},
      {"catch-breath",
       {"key-times: start bent rise end (achieve-goal bent, release-goal rise)",
        "  hold-duration  duration (s)  range 0..20 s, outside: clamp  default 1.5 (style)",
        "  left-hand-on-thigh  at bent, within 10 mm",
        "  right-hand-on-thigh  at bent, within 10 mm"}},
      {"fist-shake",
       {"key-times: start raise shaken end (achieve-goal raise, release-goal shaken)",
        "  hand  enumeration  range left|right, outside: clamp  default right (model)",
        "  repetitions  scalar  range 1..12, outside: clamp  default 3 (style)",
        "  target  target (m)  range x -20..20, y -1..20, z 0.5..50 m, outside: clamp  default "
        "-0.318537205,3.35265808,2.3663402 (model)",
        "  fist  at raise, within 10 mm", "  aim  at raise, within 3 deg"}},
      {"foot-stomp",
       {"key-times: start set strike struck end (achieve-goal strike, release-goal struck)",
        "  foot  enumeration  range left|right, outside: clamp  default right (model)",
        "  repetitions  scalar  range 1..8, outside: clamp  default 1 (style)",
        "  strike  at strike, within 10 mm"}},
      {"shrug",
       {"key-times: start up down end (achieve-goal up, release-goal down)",
        "  hold-duration  duration (s)  range 0..10 s, outside: clamp  default 0.4 (style)",
        "  left-palm  at up, within 10 mm", "  right-palm  at up, within 10 mm"}},
  };
  const CommandResult list = run_shaker("list");
  ASSERT_EQ(list.status, 0) << list.err;
  for (const Expected& e : expected) {
    const CommandResult r = run_shaker(std::string("describe ") + e.model);
    ASSERT_EQ(r.status, 0) << e.model << ": " << r.err;
    for (const std::string& line : e.lines)
      EXPECT_TRUE(has(r.out, line)) << e.model << ": " << line;
    const std::string styles = std::string(e.model) == "shrug" ? "default dismissive" : "default";
    EXPECT_TRUE(has(r.out, "styles: " + styles)) << e.model;
    EXPECT_TRUE(has(list.out, std::string(e.model) + ": " + styles + "\n")) << e.model;
  }
}

TEST(GestureDescribe, ActPerformsAGestureAndRefusesBadValues) {
  const CommandResult r = run_shaker("act foot-stomp foot=left repetitions=2 --no-render");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "act: model=foot-stomp style=default frames=70 goal_error_mm=0.00"))
      << r.out;
  const CommandResult bad = run_shaker("act fist-shake repetitions=2.5 --no-render");
  EXPECT_NE(bad.status, 0);
  EXPECT_TRUE(has(bad.err, "parameter 'repetitions' = 2.5 is not a whole number of cycles"))
      << bad.err;
  const CommandResult aimed = run_shaker("act fist-shake target=2,1.5,2 --no-render");
  ASSERT_EQ(aimed.status, 0) << aimed.err;
  EXPECT_TRUE(has(aimed.out, "goal_error_mm=0.00 goal_error_deg=0.00")) << aimed.out;
  const CommandResult nobody = run_shaker("act fist-shake target=bob:Head.eyes --no-render");
  EXPECT_NE(nobody.status, 0);
  EXPECT_TRUE(has(nobody.err, "no actor handle 'bob:Head.eyes' in the world")) << nobody.err;
  const CommandResult side = run_shaker("act ah-ha hand=middle --no-render");
  EXPECT_NE(side.status, 0);
  EXPECT_TRUE(has(side.err, "hand")) << side.err;
  EXPECT_NE(run_shaker("describe fist-shak").status, 0);
  EXPECT_TRUE(has(run_shaker("describe fist-shak").err, "did you mean 'fist-shake'?"));
}

}  // namespace
}  // namespace shaker::test
