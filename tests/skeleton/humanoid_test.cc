#include "skeleton/humanoid.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {
namespace {

Vec3 joint_position(const Pose& p, int bodypart) {
  return world_point(humanoid(), p, bodypart, Vec3(0.0));
}

TEST(Humanoid, CountsOfTheCanonicalCharacter) {
  const CharacterModel& h = humanoid();
  EXPECT_EQ(h.bodypart_count(), 21);
  EXPECT_EQ(h.group_count(), 7);
  EXPECT_EQ(h.dof_count(), 49);
  EXPECT_NEAR(h.total_mass(), 75.0, 1e-9);
  EXPECT_EQ(h.group_name(kGroupLeftArm), "Left_Arm");
  EXPECT_EQ(h.group_members(kGroupLeftArm).size(), 4u);
  EXPECT_EQ(h.parent_group(kGroupLeftArm), kGroupTorso);
  EXPECT_EQ(h.parent_group(kGroupWaist), -1);
  EXPECT_EQ(h.bodypart(kRHand).name, "R_Hand");
}

TEST(Humanoid, RestPoseHeightsMatchTheTable) {
  const CharacterModel& h = humanoid();
  const Pose p = h.rest_pose();
  EXPECT_NEAR(joint_position(p, kWaist).y, 1.00, 1e-12);
  EXPECT_NEAR(joint_position(p, kLFoot).y, 0.07, 1e-12);
  EXPECT_NEAR(joint_position(p, kRFoot).y, 0.07, 1e-12);
  EXPECT_NEAR(joint_position(p, kLToes).y, 0.02, 1e-12);
  EXPECT_NEAR(handle_position(h, p, h.handle("R_Foot.ball")).y, 0.02, 1e-12);
  // Foot soles touch the floor; the toes boxes sit 5 mm above it.
  const Bodypart& foot = h.bodypart(kLFoot);
  EXPECT_NEAR(world_point(h, p, kLFoot, foot.shape.centre - Vec3(0, foot.shape.extent.y / 2, 0)).y,
              0.0, 1e-12);
  const Bodypart& toes = h.bodypart(kLToes);
  EXPECT_NEAR(world_point(h, p, kLToes, toes.shape.centre - Vec3(0, toes.shape.extent.y / 2, 0)).y,
              0.005, 1e-12);
  EXPECT_NEAR(handle_position(h, p, h.handle("R_Hand.palm")).y, 0.80, 1e-12);
  EXPECT_NEAR(handle_position(h, p, h.handle("Head.eyes")).y, 1.70, 1e-12);
}

TEST(Humanoid, LeftIsPlusX) {
  const Pose p = humanoid().rest_pose();
  EXPECT_NEAR(joint_position(p, kLBicep).x, 0.19, 1e-12);
  EXPECT_NEAR(joint_position(p, kRThigh).x, -0.09, 1e-12);
}

TEST(Humanoid, ThighMinusSxBringsTheKneeForward) {
  const CharacterModel& h = humanoid();
  Pose p = h.rest_pose();
  const double d[3] = {0.0, -0.5, 0.0};
  p.rotations[kLThigh] = joint_to_quat(h.bodypart(kLThigh).joint, d);
  const Vec3 knee = joint_position(p, kLShin);
  EXPECT_NEAR(knee.z, 0.44 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(knee.y, 0.93 - 0.44 * std::cos(0.5), 1e-12);
}

TEST(Humanoid, KneePlusXBendsTheShinBack) {
  const CharacterModel& h = humanoid();
  Pose p = h.rest_pose();
  const double d[1] = {0.6};
  p.rotations[kRShin] = joint_to_quat(h.bodypart(kRShin).joint, d);
  EXPECT_NEAR(joint_position(p, kRFoot).z, -0.42 * std::sin(0.6), 1e-12);
}

TEST(Humanoid, LeftBicepPlusSzRaisesTheArmSideways) {
  const CharacterModel& h = humanoid();
  Pose p = h.rest_pose();
  const double d[3] = {0.0, 0.0, kPi / 2};
  p.rotations[kLBicep] = joint_to_quat(h.bodypart(kLBicep).joint, d);
  const Vec3 elbow = joint_position(p, kLForearm);
  EXPECT_NEAR(elbow.x, 0.19 + 0.33, 1e-12);
  EXPECT_NEAR(elbow.y, joint_position(p, kLBicep).y, 1e-12);
}

TEST(Humanoid, ElbowMinusXBringsTheForearmForward) {
  const CharacterModel& h = humanoid();
  Pose p = h.rest_pose();
  const double d[2] = {-kPi / 2, 0.0};
  p.rotations[kLForearm] = joint_to_quat(h.bodypart(kLForearm).joint, d);
  const Vec3 wrist = joint_position(p, kLHand);
  EXPECT_NEAR(wrist.z, 0.26, 1e-12);
  EXPECT_NEAR(wrist.y, joint_position(p, kLForearm).y, 1e-12);
}

TEST(Humanoid, ChestPlusXBendsForwardAndToesMinusXLiftTheToes) {
  const CharacterModel& h = humanoid();
  Pose p = h.rest_pose();
  const double bend[1] = {0.3}, lift[1] = {-0.5};
  p.rotations[kChest] = joint_to_quat(h.bodypart(kChest).joint, bend);
  p.rotations[kLToes] = joint_to_quat(h.bodypart(kLToes).joint, lift);
  EXPECT_NEAR(joint_position(p, kNeck).z, 0.25 * std::sin(0.3), 1e-12);
  EXPECT_GT(world_point(h, p, kLToes, Vec3(0, 0, 0.06)).y, 0.02 + 0.02);
}

TEST(Humanoid, MirrorMapPairsLeftAndRight) {
  const CharacterModel& h = humanoid();
  for (int b = 0; b < h.bodypart_count(); ++b) {
    const Bodypart& part = h.bodypart(b);
    EXPECT_EQ(h.bodypart(part.mirror).mirror, b);
    const std::string& n = part.name;
    if (n.rfind("L_", 0) == 0) {
      EXPECT_EQ(h.bodypart(part.mirror).name, "R_" + n.substr(2));
    }
    if (n.find('_') == std::string::npos) {
      EXPECT_EQ(part.mirror, b);
    }
    // Mirrored offsets are reflections in x.
    const Bodypart& m = h.bodypart(part.mirror);
    EXPECT_DOUBLE_EQ(m.offset.x, -part.offset.x);
    EXPECT_DOUBLE_EQ(m.mass, part.mass);
  }
}

TEST(Humanoid, CentreOfMassAtRestIsOnTheMidline) {
  const Vec3 c = centre_of_mass(humanoid(), humanoid().rest_pose());
  EXPECT_NEAR(c.x, 0.0, 1e-12);
  EXPECT_GT(c.y, 0.9);
  EXPECT_LT(c.y, 1.1);
}

TEST(Humanoid, StandardHandles) {
  const CharacterModel& h = humanoid();
  EXPECT_EQ(h.handle("L_Hand.palm").bodypart, kLHand);
  EXPECT_DOUBLE_EQ(h.handle("R_Hand.fingertip").point.y, -0.19);
  EXPECT_DOUBLE_EQ(h.handle("L_Foot.heel").point.z, -0.05);
  EXPECT_THROW(h.handle("L_Hand.plam"), Error);
  try {
    h.handle("L_Hand.plam");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'L_Hand.palm'"), std::string::npos);
  }
  EXPECT_EQ(h.bodypart_index("R_Shin"), kRShin);
  EXPECT_THROW(h.bodypart_index("R_Shn"), Error);
}

}  // namespace
}  // namespace shaker
