// Clip-trajectory: the centre of mass on the ballistic parabola between take-off and landing.
#include "clip/trajectory.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "core/error.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::test {
namespace {

Vec3 com(const Clip& c, double t) { return centre_of_mass(H(), pose_of(c, t)); }

TEST(ClipTrajectory, CentreOfMassFollowsTheParabola) {
  const auto base = keyframed_motion(1.0);  // arms and legs swing, the root walks 1 m/s
  const double t0 = 0.2, t1 = 0.8, g = 9.81, T = t1 - t0;
  const ClipTrajectory jump(base, t0, t1);
  const Vec3 c0 = com(*base, t0), c1 = com(*base, t1);
  const Vec3 v0 = (c1 - c0) / T + Vec3(0.0, 0.5 * g * T, 0.0);
  EXPECT_LT(glm::length(jump.launch_velocity() - v0), 1e-12);
  for (int i = 0; i <= 60; ++i) {
    const double t = t0 + T * i / 60.0, s = t - t0;
    const Vec3 expect = c0 + v0 * s - Vec3(0.0, 0.5 * g * s * s, 0.0);
    EXPECT_LT(glm::length(com(jump, t) - expect), 1e-9) << t;
  }
  // Apex at v0y / g after take-off, v0y^2 / (2 g) above the take-off height.
  const double ta = t0 + v0.y / g;
  ASSERT_GT(ta, t0);
  ASSERT_LT(ta, t1);
  EXPECT_NEAR(com(jump, ta).y, c0.y + v0.y * v0.y / (2.0 * g), 1e-9);
  EXPECT_NEAR(com(jump, 0.5).y - 0.5 * (c0.y + c1.y), g * T * T / 8.0, 1e-9);  // mid-flight
  // Landing and take-off are where the original motion put them.
  EXPECT_LT(glm::length(com(jump, t1) - c1), 1e-12);
  EXPECT_LT(glm::length(com(jump, t0) - c0), 1e-12);
  // The rest of the motion is kept: joint rotations, and everything outside the flight.
  const Pose a = pose_of(*base, 0.5), b = pose_of(jump, 0.5);
  for (int p = 0; p < H().bodypart_count(); ++p) EXPECT_EQ(a.rotations[p], b.rotations[p]);
  EXPECT_EQ(pose_distance(pose_of(jump, 0.1), pose_of(*base, 0.1)), 0.0);
  EXPECT_EQ(pose_distance(pose_of(jump, 0.9), pose_of(*base, 0.9)), 0.0);
  EXPECT_EQ(jump.translation(0.5), b.root);
}

TEST(ClipTrajectory, RejectsInvalidInput) {
  const auto base = keyframed_motion(1.0);
  EXPECT_THROW(ClipTrajectory(nullptr, 0.2, 0.8), Error);
  EXPECT_THROW(ClipTrajectory(base, 0.8, 0.2), Error);
  EXPECT_THROW(ClipTrajectory(base, 0.5, 0.5), Error);
  EXPECT_THROW(ClipTrajectory(base, NAN, 0.8), Error);
  EXPECT_THROW(ClipTrajectory(base, -0.5, 0.8), Error);
  EXPECT_THROW(ClipTrajectory(base, 0.2, 1.5), Error);
  EXPECT_THROW(ClipTrajectory(base, 0.2, 0.8, 0.0), Error);
  EXPECT_THROW(ClipTrajectory(base, 0.2, 0.8, -9.81), Error);
  const auto partial = keyframed_motion(1.0, 0.125, 0.0, group_bit(kGroupLeftArm));
  EXPECT_THROW(ClipTrajectory(partial, 0.2, 0.8), Error);
}

}  // namespace
}  // namespace shaker::test
