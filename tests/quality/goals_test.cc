// Goal errors at the goals' frames: millimetres for positions, degrees for directions.
#include <gtest/gtest.h>

#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

Goal position_goal(std::string name, std::string handle, double time, Vec3 target,
                   double tolerance) {
  return {std::move(name), GoalKind::kPosition, std::move(handle), time,
          target,          Vec3(0, 0, 1),       tolerance};
}

Goal direction_goal(std::string name, std::string handle, double time, Vec3 target, Vec3 axis,
                    double tolerance) {
  return {std::move(name), GoalKind::kDirection, std::move(handle), time, target, axis, tolerance};
}

TEST(QualityGoals, PositionErrorInMillimetresAtTheNearestFrame) {
  // The body slides 10 mm per frame along x; the goal at t = 0.31 s is checked at frame 9
  // (0.31 * 30 = 9.3), where the palm is 90 mm from its rest position.
  const MotionFrames m = sliding(12, Vec3(0.01, 0.0, 0.0));
  const Vec3 palm = handle_at(rest(), "L_Hand.palm");
  const Goal goals[] = {
      position_goal("touch", "L_Hand.palm", 0.31, palm + Vec3(0.09, 0.003, 0.004), 0.01),
      position_goal("miss", "L_Hand.palm", 0.31, palm + Vec3(0.09, 0.0, 0.02), 0.01)};
  const Metrics r = measure_motion(m, {}, goals);
  ASSERT_EQ(r.goals.size(), 2u);
  EXPECT_EQ(r.goals[0].frame, 9);
  EXPECT_NEAR(r.goals[0].error, 5.0, 1e-9);
  EXPECT_NEAR(r.goals[0].tolerance, 10.0, 1e-12);
  EXPECT_TRUE(r.goals[0].met);
  EXPECT_NEAR(r.goals[1].error, 20.0, 1e-9);
  EXPECT_FALSE(r.goals[1].met);
  ASSERT_TRUE(r.goal_error_mm.has_value());
  EXPECT_NEAR(*r.goal_error_mm, 20.0, 1e-9);  // the largest
  EXPECT_FALSE(r.goal_error_deg.has_value());
}

TEST(QualityGoals, DirectionErrorInDegrees) {
  // The head turned 30 degrees to its left (about +y): its +z axis points along
  // (sin 30, 0, cos 30). A target straight ahead of the eyes is 30 degrees off; one along the
  // turned axis is met.
  Pose p = rest();
  p.rotations[kHead] = axis_angle(Vec3(0, 1, 0), 30.0 * kDegToRad);
  const Vec3 eyes = handle_at(p, "Head.eyes");
  const Vec3 turned(std::sin(30.0 * kDegToRad), 0.0, std::cos(30.0 * kDegToRad));
  const Goal goals[] = {
      direction_goal("ahead", "Head.eyes", 0.0, eyes + Vec3(0, 0, 2), Vec3(0, 0, 1), 0.01),
      direction_goal("turned", "Head.eyes", 0.0, eyes + 3.0 * turned, Vec3(0, 0, 5), 0.01)};
  const Metrics r = measure_motion(motion_of({p}), {}, goals);
  EXPECT_NEAR(r.goals[0].error, 30.0, 1e-9);
  EXPECT_FALSE(r.goals[0].met);
  EXPECT_NEAR(r.goals[1].error, 0.0, 1e-6);
  EXPECT_TRUE(r.goals[1].met);
  EXPECT_NEAR(r.goals[1].tolerance, 0.01 * kRadToDeg, 1e-12);
  ASSERT_TRUE(r.goal_error_deg.has_value());
  EXPECT_NEAR(*r.goal_error_deg, 30.0, 1e-9);
  EXPECT_FALSE(r.goal_error_mm.has_value());
}

TEST(QualityGoals, AnOppositeAxisIs180Degrees) {
  const Vec3 eyes = handle_at(rest(), "Head.eyes");
  const Goal g = direction_goal("back", "Head.eyes", 0.0, eyes - Vec3(0, 0, 1), Vec3(0, 0, 1), 0);
  EXPECT_NEAR(*measure(motion_of({rest()}), {}, {g}).goal_error_deg, 180.0, 1e-9);
}

TEST(QualityGoals, NoGoalsGiveNone) {
  const Metrics r = measure(motion_of({rest()}));
  EXPECT_FALSE(r.goal_error_mm.has_value());
  EXPECT_FALSE(r.goal_error_deg.has_value());
  EXPECT_TRUE(r.goals.empty());
}

TEST(QualityGoals, ATargetAtItsHandleHasNoDirection) {
  const Vec3 eyes = handle_at(rest(), "Head.eyes");
  const Goal g = direction_goal("here", "Head.eyes", 0.0, eyes, Vec3(0, 0, 1), 0.1);
  try {
    measure(motion_of({rest()}), {}, {g});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "quality: goal 'here': the target is at the handle Head.eyes at frame 0 (within 1 "
                 "nm), so there is no direction to point");
  }
}

}  // namespace
}  // namespace shaker::quality::test
