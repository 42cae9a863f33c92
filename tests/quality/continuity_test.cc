// Continuity: the pop ratio of every handle's frame-to-frame steps.
#include <gtest/gtest.h>

#include <cmath>

#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

// 31 frames walking 10 mm per frame along +x.
std::vector<Pose> walk() {
  std::vector<Pose> poses;
  for (int f = 0; f < 31; ++f) poses.push_back(moved(Vec3(0.01 * f, 0.0, 0.0)));
  return poses;
}

const double kPop = std::sqrt(50.0 * 50.0 + 10.0 * 10.0) / 10.0;  // a 50 mm sideways jump

TEST(QualityContinuity, SteadyMotionHasRatioOne) {
  EXPECT_NEAR(measure(motion_of(walk())).pop_ratio, 1.0, 1e-9);
}

// 0 to 1 and back with zero velocity at the ends (a minimum-jerk-like ease).
double ease(double u) { return u * u * (3.0 - 2.0 * u); }

TEST(QualityContinuity, SmoothMotionStaysNearOne) {
  // Over 3 s at 30 fps, walking 0.3 m/s: both arms raised 60 degrees forward and lowered
  // again, the left knee bending 30 degrees and straightening. Every handle's step changes
  // slowly, so no step is much larger than the steps around it.
  std::vector<Pose> poses;
  for (int f = 0; f <= 90; ++f) {
    const double t = f / 30.0, u = ease(t < 1.5 ? t / 1.5 : (3.0 - t) / 1.5);
    Pose p = moved(Vec3(0.0, 0.0, 0.3 * t));
    p.rotations[kLBicep] = axis_angle(Vec3(1, 0, 0), -60.0 * kDegToRad * u);
    p.rotations[kRBicep] = axis_angle(Vec3(1, 0, 0), -60.0 * kDegToRad * u);
    p.rotations[kLShin] =
        axis_angle(Vec3(1, 0, 0), 30.0 * kDegToRad * std::pow(std::sin(kPi * t / 3.0), 2));
    poses.push_back(p);
  }
  const double r = measure(motion_of(poses)).pop_ratio;
  EXPECT_GT(r, 1.0);
  EXPECT_LT(r, 1.01);  // 1.004: the hands at their fastest
}

TEST(QualityContinuity, OneFramePopIsMeasuredAgainstTheMotionAroundIt) {
  // Frame 15 jumps 50 mm sideways and frame 16 is back on the path: two 51 mm steps among
  // 10 mm ones. Against its own return step the pop would read 1; against the steps flanking
  // the pair it reads sqrt(50^2 + 10^2) / 10.
  std::vector<Pose> poses = walk();
  poses[15].root.z += 0.05;
  EXPECT_NEAR(measure(motion_of(poses)).pop_ratio, kPop, 1e-9);
}

TEST(QualityContinuity, JumpThatStaysIsAPop) {
  // From frame 15 on the motion continues 50 mm to the side: one 51 mm step.
  std::vector<Pose> poses = walk();
  for (int f = 15; f < 31; ++f) poses[f].root.z += 0.05;
  EXPECT_NEAR(measure(motion_of(poses)).pop_ratio, kPop, 1e-9);
}

TEST(QualityContinuity, SlowStepsAreMeasuredAgainstOneMillimetre) {
  // Still except for one 5 mm jump of the left hand at frame 4: its neighbours are 0, so the
  // step is measured against 1 mm. A still motion has ratio 0 (no step at all).
  std::vector<Pose> poses(10, rest());
  EXPECT_EQ(measure(motion_of(poses)).pop_ratio, 0.0);
  const Vec3 before = handle_at(rest(), "L_Hand.fingertip");
  for (int f = 4; f < 10; ++f) poses[f].rotations[kLHand] = axis_angle(Vec3(0, 0, 1), 0.05 / 0.19);
  const double jump = glm::length(handle_at(poses[4], "L_Hand.fingertip") - before);
  EXPECT_NEAR(jump, 0.19 * 2.0 * std::sin(0.025 / 0.19), 1e-12);
  EXPECT_NEAR(measure(motion_of(poses)).pop_ratio, jump / 0.001, 1e-9);
}

TEST(QualityContinuity, EndStepsAreOnlyNeighbours) {
  // The last step doubles: measured against the step before it alone, any motion that speeds
  // up as it ends would pop, so the first and last steps are not measured themselves.
  std::vector<Pose> poses = walk();
  poses[30].root.x += 0.01;
  EXPECT_NEAR(measure(motion_of(poses)).pop_ratio, 1.0, 1e-9);
  poses[30].root.x -= 0.01;
  poses[29].root.x += 0.01;  // now the second-to-last step doubles: 20 mm against 10 and 0
  EXPECT_NEAR(measure(motion_of(poses)).pop_ratio, 2.0, 1e-9);
}

TEST(QualityContinuity, FewerThanFourFramesHaveNoRatio) {
  EXPECT_EQ(measure(motion_of({rest(), moved(Vec3(0.1, 0, 0)), rest()})).pop_ratio, 0.0);
  EXPECT_EQ(measure(motion_of({rest(), moved(Vec3(0.1, 0, 0))})).pop_ratio, 0.0);
  EXPECT_EQ(measure(motion_of({rest()})).pop_ratio, 0.0);
}

// Per handle, in the model's order: where a motion pops, not only how much. The left hand's
// 5 mm jump at frame 4 shows on its two hand handles alone, at the frame it arrives at; the
// largest is the motion's pop_ratio.
TEST(QualityContinuity, EachHandlesRatioAndTheFrameOfItsWorstStep) {
  std::vector<Pose> poses(10, rest());
  for (int f = 4; f < 10; ++f) poses[f].rotations[kLHand] = axis_angle(Vec3(0, 0, 1), 0.05 / 0.19);
  const std::vector<HandlePop> pops = handle_pop_ratios(motion_of(poses));
  ASSERT_EQ(pops.size(), H().handles().size());
  double worst = 0.0;
  for (size_t i = 0; i < pops.size(); ++i) {
    const std::string& name = H().handles()[i].name;
    EXPECT_EQ(pops[i].handle, name);
    const bool hand = name == "L_Hand.palm" || name == "L_Hand.fingertip";
    EXPECT_EQ(pops[i].pop_ratio > 0.0, hand) << name;
    EXPECT_EQ(pops[i].frame, hand ? 4 : 0) << name;
    worst = std::max(worst, pops[i].pop_ratio);
  }
  EXPECT_EQ(worst, measure(motion_of(poses)).pop_ratio);
  // The motion is validated as measure_motion validates it.
  poses[2].rotations[kLHand] = Quat(2.0, 0.0, 0.0, 0.0);
  EXPECT_THROW(handle_pop_ratios(motion_of(poses)), Error);
}

}  // namespace
}  // namespace shaker::quality::test
