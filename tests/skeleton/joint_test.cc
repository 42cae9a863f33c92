#include "skeleton/joint.h"

#include <gtest/gtest.h>

#include <random>

#include "skeleton/ball_socket.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

// Random native DOFs inside each joint's limits (rejection sampling for the swing ellipse).
void random_in_limits(const Joint& j, std::mt19937& rng, double* d) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    for (int i = 0; i < rotation_dof_count(j.type); ++i) {
      d[i] = j.limits[i].min + u(rng) * (j.limits[i].max - j.limits[i].min);
    }
    if (joint_within_limits(j, std::span<const double>(d, 3))) return;
  }
}

TEST(Joint, DofCountsOfEachType) {
  EXPECT_EQ(dof_count(JointType::kRigidBody), 6);
  EXPECT_EQ(dof_count(JointType::kHinge), 1);
  EXPECT_EQ(dof_count(JointType::kPivot), 2);
  EXPECT_EQ(dof_count(JointType::kBallSocket), 3);
  EXPECT_EQ(dof_count(JointType::kElbow), 2);
}

TEST(Joint, EveryHumanoidJointRoundTripsInsideItsLimits) {
  const CharacterModel& h = humanoid();
  std::mt19937 rng(7);
  for (int b = 1; b < h.bodypart_count(); ++b) {
    const Joint& j = h.bodypart(b).joint;
    for (int k = 0; k < 200; ++k) {
      double d[3] = {0, 0, 0}, back[3] = {0, 0, 0};
      random_in_limits(j, rng, d);
      joint_from_quat(j, joint_to_quat(j, d), back);
      for (int i = 0; i < rotation_dof_count(j.type); ++i) {
        ASSERT_NEAR(back[i], d[i], 1e-9) << h.bodypart(b).name << " dof " << i;
      }
    }
  }
}

TEST(Joint, PivotOrderIsFirstAxisThenRotatedSecond) {
  Joint j;
  j.type = JointType::kPivot;
  j.axes = {2, 1};  // z then y, as the shoulders
  const double d[2] = {0.3, -0.4};
  const Quat expected = axis_angle(Vec3(0, 0, 1), 0.3) * axis_angle(Vec3(0, 1, 0), -0.4);
  EXPECT_NEAR(angle_between(joint_to_quat(j, d), expected), 0.0, 1e-12);
}

TEST(Joint, PivotProjectsAnInexpressibleTwist) {
  Joint j;
  j.type = JointType::kPivot;
  j.axes = {0, 2};  // the neck: x then z, no twist about y
  double d[2];
  joint_from_quat(j, axis_angle(Vec3(0, 1, 0), 0.5), d);
  EXPECT_NEAR(d[0], 0.0, 1e-12);
  EXPECT_NEAR(d[1], 0.0, 1e-12);
}

TEST(Joint, BallSocketIsSwingTimesTwist) {
  Joint j;
  j.type = JointType::kBallSocket;
  const double d[3] = {0.4, -0.6, 0.2};
  const Quat expected = quat_exp(Vec3(-0.6, 0, 0.2)) * axis_angle(Vec3(0, 1, 0), 0.4);
  EXPECT_NEAR(angle_between(joint_to_quat(j, d), expected), 0.0, 1e-12);
}

TEST(Joint, HingeClampsToItsRange) {
  const Joint& knee = humanoid().bodypart(kLShin).joint;
  double d[1] = {-0.3};
  EXPECT_FALSE(joint_within_limits(knee, d));
  EXPECT_TRUE(joint_clamp(knee, d));
  EXPECT_DOUBLE_EQ(d[0], 0.0);
  d[0] = 3.0;
  joint_clamp(knee, d);
  EXPECT_NEAR(d[0], 150.0 * kDegToRad, 1e-12);
  d[0] = 1.0;
  EXPECT_FALSE(joint_clamp(knee, d));
  EXPECT_DOUBLE_EQ(d[0], 1.0);
}

TEST(Joint, BallSwingClampsToTheNearestPointOfItsEllipseQuadrant) {
  const Joint& hip = humanoid().bodypart(kLThigh).joint;  // sx -120..20, sz -25..45
  const SwingBounds b{hip.limits[1].min, hip.limits[1].max, hip.limits[2].min, hip.limits[2].max};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 300; ++k) {
    double d[3] = {u(rng), u(rng), u(rng)};
    const double sx = d[1], sz = d[2];
    joint_clamp(hip, d);
    ASSERT_TRUE(joint_within_limits(hip, d, 1e-9));
    EXPECT_GE(d[0], hip.limits[0].min - 1e-12);
    EXPECT_LE(d[0], hip.limits[0].max + 1e-12);
    if (swing_ellipse_measure(b, sx, sz) <= 1.0) continue;
    // On the boundary, and no sampled boundary point of the region is nearer.
    EXPECT_NEAR(swing_ellipse_measure(b, d[1], d[2]), 1.0, 1e-9);
    const double dist = std::hypot(d[1] - sx, d[2] - sz);
    for (int s = 0; s < 720; ++s) {
      const double a = s * kPi / 360.0;
      const double x = std::cos(a), z = std::sin(a);
      const double px = x * (x >= 0 ? b.sx_max : -b.sx_min),
                   pz = z * (z >= 0 ? b.sz_max : -b.sz_min);
      EXPECT_GE(std::hypot(px - sx, pz - sz), dist - 1e-6);
    }
  }
}

TEST(Joint, BallSwingJustOutsideItsEllipseMovesNoFurtherThanTheRadialProjection) {
  // IK steps along the cone's tangent leave the swing just outside: the nearest point is then
  // within the (never nearer) radial projection's distance, and on the boundary.
  const Joint& shoulder = humanoid().bodypart(kRBicep).joint;  // very uneven quadrants
  const SwingBounds b{shoulder.limits[1].min, shoulder.limits[1].max, shoulder.limits[2].min,
                      shoulder.limits[2].max};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi), excess(1e-9, 1e-2);
  for (int k = 0; k < 300; ++k) {
    const double a = angle(rng), x = std::cos(a), z = std::sin(a);
    const double px = x * (x >= 0 ? b.sx_max : -b.sx_min), pz = z * (z >= 0 ? b.sz_max : -b.sz_min);
    const double e = 1.0 + excess(rng);
    double sx = px * e, sz = pz * e;
    clamp_swing(b, sx, sz);
    EXPECT_NEAR(swing_ellipse_measure(b, sx, sz), 1.0, 1e-9);
    EXPECT_LE(swing_ellipse_measure(b, sx, sz), 1.0 + 1e-12);
    EXPECT_LE(std::hypot(sx - px * e, sz - pz * e),
              std::hypot(px * (e - 1.0), pz * (e - 1.0)) + 1e-12);
  }
}

TEST(Joint, ClampRotationKeepsInLimitRotations) {
  const Joint& head = humanoid().bodypart(kHead).joint;
  const double d[3] = {0.2, 0.1, -0.1};
  const Quat q = joint_to_quat(head, d);
  EXPECT_NEAR(angle_between(joint_clamp_rotation(head, q), q), 0.0, 1e-12);
}

TEST(Joint, DofNamesFollowTheStyleSyntax) {
  const CharacterModel& h = humanoid();
  EXPECT_EQ(dof_name(h.bodypart(kLBicep).joint, 0), "twist");
  EXPECT_EQ(dof_name(h.bodypart(kLBicep).joint, 2), "sz");
  EXPECT_EQ(dof_name(h.bodypart(kNeck).joint, 1), "z");
  EXPECT_EQ(dof_name(h.bodypart(kLShoulder).joint, 0), "z");
}

}  // namespace
}  // namespace shaker
