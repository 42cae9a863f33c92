// The one-line report and metrics.json: exact strings and bytes.
#include <gtest/gtest.h>

#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

Metrics example() {
  Metrics m;
  m.frames = 61;
  m.goal_error_mm = 0.414;
  m.skate_mm = 0.1234;
  m.skate_p95_mm = 0.29996;
  m.penetration_mm = -0.0;
  m.float_mm = 0.8;
  m.limit_violations = 3;
  m.pop_ratio = 1.4321;
  m.com_outside_frames = 2;
  m.jerk_p95 = 12.345;
  return m;
}

TEST(QualityFormat, LineHasEveryKeyInOrderWithTwoDecimals) {
  EXPECT_EQ(format_metrics(example()),
            "goal_error_mm=0.41 goal_error_deg=none skate_mm=0.12 skate_p95_mm=0.30 "
            "penetration_mm=0.00 float_mm=0.80 limit_violations=3 pop_ratio=1.43 "
            "com_outside_frames=2 jerk_p95=12.35");
}

TEST(QualityFormat, EmptyMotionLine) {
  EXPECT_EQ(format_metrics(measure(motion_of({}))),
            "goal_error_mm=none goal_error_deg=none skate_mm=0.00 skate_p95_mm=0.00 "
            "penetration_mm=0.00 float_mm=0.00 limit_violations=0 pop_ratio=0.00 "
            "com_outside_frames=0 jerk_p95=0.00");
}

TEST(QualityFormat, JsonBytes) {
  Metrics m = example();
  m.goal_error_deg = 2.5;
  m.goals = {{"touch \"it\"", GoalKind::kPosition, "L_Hand.palm", 30, 0.414, 10.0, true},
             {"look", GoalKind::kDirection, "Head.eyes", 45, 2.5, 1.0, false}};
  EXPECT_EQ(metrics_json(m),
            "{\n"
            "  \"frames\": 61,\n"
            "  \"goal_error_mm\": 0.4140,\n"
            "  \"goal_error_deg\": 2.5000,\n"
            "  \"skate_mm\": 0.1234,\n"
            "  \"skate_p95_mm\": 0.3000,\n"
            "  \"penetration_mm\": 0.0000,\n"
            "  \"float_mm\": 0.8000,\n"
            "  \"limit_violations\": 3,\n"
            "  \"pop_ratio\": 1.4321,\n"
            "  \"com_outside_frames\": 2,\n"
            "  \"jerk_p95\": 12.3450,\n"
            "  \"goals\": [\n"
            "    {\"name\": \"touch \\\"it\\\"\", \"kind\": \"position\", \"handle\": "
            "\"L_Hand.palm\", \"frame\": 30, \"error_mm\": 0.4140, \"tolerance_mm\": 10.0000, "
            "\"met\": true},\n"
            "    {\"name\": \"look\", \"kind\": \"direction\", \"handle\": \"Head.eyes\", "
            "\"frame\": 45, \"error_deg\": 2.5000, \"tolerance_deg\": 1.0000, \"met\": false}\n"
            "  ]\n"
            "}\n");
}

TEST(QualityFormat, JsonWithoutGoalsWritesNull) {
  EXPECT_EQ(metrics_json(measure(motion_of({}))),
            "{\n"
            "  \"frames\": 0,\n"
            "  \"goal_error_mm\": null,\n"
            "  \"goal_error_deg\": null,\n"
            "  \"skate_mm\": 0.0000,\n"
            "  \"skate_p95_mm\": 0.0000,\n"
            "  \"penetration_mm\": 0.0000,\n"
            "  \"float_mm\": 0.0000,\n"
            "  \"limit_violations\": 0,\n"
            "  \"pop_ratio\": 0.0000,\n"
            "  \"com_outside_frames\": 0,\n"
            "  \"jerk_p95\": 0.0000,\n"
            "  \"goals\": []\n"
            "}\n");
}

TEST(QualityFormat, MeasuredTwiceGivesTheSameBytes) {
  // A small measured case: 4 frames sliding 2 mm per frame with the left heel planted and one
  // goal on the palm at frame 3.
  const MotionFrames m = sliding(4, Vec3(0.002, 0.0, 0.0));
  const Vec3 palm = handle_at(moved(Vec3(0.006, 0.0, 0.0)), "L_Hand.palm");
  const std::vector<Goal> goals = {
      {"palm", GoalKind::kPosition, "L_Hand.palm", 0.1, palm + Vec3(0, 0, 0.001), {0, 0, 1}, 0}};
  const std::string json = metrics_json(measure(m, {{"L_Foot.heel", 0, 3}}, goals));
  EXPECT_EQ(json, metrics_json(measure(m, {{"L_Foot.heel", 0, 3}}, goals)));
  EXPECT_EQ(json,
            "{\n"
            "  \"frames\": 4,\n"
            "  \"goal_error_mm\": 1.0000,\n"
            "  \"goal_error_deg\": null,\n"
            "  \"skate_mm\": 2.0000,\n"
            "  \"skate_p95_mm\": 2.0000,\n"
            "  \"penetration_mm\": 0.0000,\n"
            "  \"float_mm\": 0.0000,\n"
            "  \"limit_violations\": 0,\n"
            "  \"pop_ratio\": 1.0000,\n"
            "  \"com_outside_frames\": 0,\n"
            "  \"jerk_p95\": 0.0000,\n"
            "  \"goals\": [\n"
            "    {\"name\": \"palm\", \"kind\": \"position\", \"handle\": \"L_Hand.palm\", "
            "\"frame\": 3, \"error_mm\": 1.0000, \"tolerance_mm\": 0.0000, \"met\": false}\n"
            "  ]\n"
            "}\n");
}

}  // namespace
}  // namespace shaker::quality::test
