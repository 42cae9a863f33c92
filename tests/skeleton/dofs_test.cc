#include "skeleton/dofs.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "skeleton/humanoid.h"

namespace shaker {
namespace {

TEST(Dofs, PoseRoundTripsThroughTheDofVector) {
  const CharacterModel& h = humanoid();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  Pose p = h.rest_pose();
  p.root = Vec3(0.3, 0.95, -1.2);
  p.rotations[0] = quat_exp(Vec3(0.1, 1.3, -0.2));
  for (int b = 1; b < h.bodypart_count(); ++b) {
    p.rotations[b] =
        joint_clamp_rotation(h.bodypart(b).joint, quat_exp(Vec3(u(rng), u(rng), u(rng))));
  }
  std::vector<double> d(h.dof_count());
  pose_to_dofs(h, p, d);
  EXPECT_DOUBLE_EQ(d[1], 0.95);
  Pose back;
  dofs_to_pose(h, d, back);
  EXPECT_NEAR(glm::length(back.root - p.root), 0.0, 1e-15);
  for (int b = 0; b < h.bodypart_count(); ++b) {
    EXPECT_NEAR(angle_between(back.rotations[b], p.rotations[b]), 0.0, 1e-9) << h.bodypart(b).name;
  }
  EXPECT_TRUE(pose_within_limits(h, back));
}

TEST(Dofs, ClampPoseBringsEveryJointInside) {
  const CharacterModel& h = humanoid();
  Pose p = h.rest_pose();
  p.rotations[kLShin] = axis_angle(Vec3(1, 0, 0), -0.5);  // knee hyperextended
  p.rotations[kNeck] = axis_angle(Vec3(0, 1, 0), 0.7);    // neck cannot twist
  p.rotations[kRBicep] = quat_exp(Vec3(0.0, 0.0, 2.5));   // right arm across the body
  EXPECT_FALSE(pose_within_limits(h, p));
  EXPECT_EQ(clamp_pose(h, p), 3);
  EXPECT_TRUE(pose_within_limits(h, p));
  EXPECT_NEAR(rotation_angle(p.rotations[kLShin]), 0.0, 1e-12);
  EXPECT_EQ(clamp_pose(h, p), 0);
}

}  // namespace
}  // namespace shaker
