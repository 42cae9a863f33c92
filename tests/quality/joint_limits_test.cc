// Joint-limit violations: bodypart-frames whose rotation lies outside the joint's limits.
#include <gtest/gtest.h>

#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

Quat about_x(double degrees) { return axis_angle(Vec3(1, 0, 0), degrees * kDegToRad); }

TEST(QualityJointLimits, CountsEachBodypartFrameOutsideItsLimitsOnce) {
  // Knees are hinges x:0:150. Frames 1..3 hyperextend the left knee by 10 degrees; frame 2
  // also the right one; frame 4 bends the left knee to 150 degrees exactly (inside).
  std::vector<Pose> poses(6, rest());
  for (int f = 1; f <= 3; ++f) poses[f].rotations[kLShin] = about_x(-10.0);
  poses[2].rotations[kRShin] = about_x(-10.0);
  poses[4].rotations[kLShin] = about_x(150.0);
  EXPECT_EQ(measure(motion_of(poses)).limit_violations, 4);
}

TEST(QualityJointLimits, ToleranceIsOneMicroradian) {
  std::vector<Pose> poses(3, rest());
  poses[0].rotations[kLShin] = axis_angle(Vec3(1, 0, 0), 150.0 * kDegToRad + 0.5e-6);
  poses[1].rotations[kLShin] = axis_angle(Vec3(1, 0, 0), 150.0 * kDegToRad + 2e-6);
  poses[2].rotations[kLShin] = axis_angle(Vec3(1, 0, 0), -2e-6);
  EXPECT_EQ(measure(motion_of(poses)).limit_violations, 2);
}

TEST(QualityJointLimits, ARotationTheJointCannotMakeIsAViolation) {
  // A knee twisted 5 degrees about its bone (y) is within its single angle's range but no
  // hinge about x can make it; a ball joint's swing outside its ellipse; a pivot's twist.
  std::vector<Pose> poses(4, rest());
  poses[0].rotations[kLShin] = about_x(30.0) * axis_angle(Vec3(0, 1, 0), 5.0 * kDegToRad);
  poses[1].rotations[kLThigh] = axis_angle(Vec3(0, 0, 1), 60.0 * kDegToRad);  // sz:-25:45
  poses[2].rotations[kNeck] = axis_angle(Vec3(0, 1, 0), 10.0 * kDegToRad);    // pivot x,z
  poses[3].rotations[kLThigh] = axis_angle(Vec3(0, 0, 1), 40.0 * kDegToRad);  // inside
  EXPECT_EQ(measure(motion_of(poses)).limit_violations, 3);
}

TEST(QualityJointLimits, TheRootHasNoLimits) {
  Pose p = rest();
  p.rotations[kWaist] = axis_angle(glm::normalize(Vec3(1, 2, 3)), 2.5);
  EXPECT_EQ(measure(motion_of({p, p})).limit_violations, 0);
}

}  // namespace
}  // namespace shaker::quality::test
