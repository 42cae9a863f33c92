// Clip-mirror: an involution that turns a left-hand reach into a right-hand one.
#include "clip/mirror.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "core/error.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::test {
namespace {

// The left arm reaches forward and out while the torso twists and the root steps sideways.
std::shared_ptr<const KeyframedPrimitive> left_reach() {
  const CharacterModel& h = H();
  KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  const std::vector<double> t = {0.0, 0.5, 1.0};
  c.rotations[kLBicep] = {
      t, {identity_quat(), quat_exp(Vec3(-0.9, 0.2, 0.5)), quat_exp(Vec3(-1.4, 0.3, 0.4))}};
  c.rotations[kLForearm] = {t, {identity_quat(), quat_exp(Vec3(-0.8, 0.1, 0)), identity_quat()}};
  c.rotations[kLHand] = {t, {identity_quat(), quat_exp(Vec3(0.0, 0.0, 0.3)), identity_quat()}};
  c.rotations[kChest] = {t, {identity_quat(), quat_exp(Vec3(0.05, 0.3, 0.1)), identity_quat()}};
  c.rotations[kWaist] = {t, {identity_quat(), quat_exp(Vec3(0.0, 0.2, 0.05)), identity_quat()}};
  c.root = {t, {Vec3(0.1, 1.0, 0.0), Vec3(0.2, 0.98, 0.1), Vec3(0.25, 1.0, 0.1)}};
  return std::make_shared<const KeyframedPrimitive>(h, std::move(c));
}

TEST(ClipMirror, TwiceIsIdentity) {
  const auto base = keyframed_motion(1.0);
  for (MirrorAxis axis : {MirrorAxis::kX, MirrorAxis::kY, MirrorAxis::kZ}) {
    const auto twice = make_mirror(make_mirror(base, axis), axis);
    for (double t : {0.0, 0.4, 0.9})
      EXPECT_LT(pose_distance(pose_of(*twice, t), pose_of(*base, t)), 1e-15);
  }
}

TEST(ClipMirror, LeftHandReachBecomesRightHandReach) {
  const CharacterModel& h = H();
  const auto reach = left_reach();
  const ClipMirror mirrored(reach);
  const Handle& lpalm = h.handle("L_Hand.palm");
  const Handle& rpalm = h.handle("R_Hand.palm");
  for (double t : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    const Pose a = pose_of(*reach, t), b = pose_of(mirrored, t);
    const Vec3 l = handle_position(h, a, lpalm), r = handle_position(h, b, rpalm);
    EXPECT_NEAR(r.x, -l.x, 1e-9) << t;
    EXPECT_NEAR(r.y, l.y, 1e-9) << t;
    EXPECT_NEAR(r.z, l.z, 1e-9) << t;
    // And the other hand too: the still right hand becomes a still left hand.
    const Vec3 l2 = handle_position(h, b, lpalm), r2 = handle_position(h, a, rpalm);
    EXPECT_NEAR(l2.x, -r2.x, 1e-9);
    EXPECT_NEAR(l2.z, r2.z, 1e-9);
  }
  // The reach is really there: the mirrored right palm moves forward by more than 0.3 m.
  const Vec3 r0 = handle_position(h, pose_of(mirrored, 0.0), rpalm);
  const Vec3 r1 = handle_position(h, pose_of(mirrored, 0.5), rpalm);
  EXPECT_GT(r1.z - r0.z, 0.3);
  EXPECT_LT(angle_between(mirrored.rotation(kRBicep, 0.5),
                          Quat(reach->rotation(kLBicep, 0.5).w, reach->rotation(kLBicep, 0.5).x,
                               -reach->rotation(kLBicep, 0.5).y, -reach->rotation(kLBicep, 0.5).z)),
            1e-15);
  EXPECT_DOUBLE_EQ(mirrored.translation(0.5).x, -0.2);
}

TEST(ClipMirror, MirrorsDefinedGroups) {
  const auto left_arm = keyframed_motion(1.0, 0.125, 0.0, group_bit(kGroupLeftArm));
  const ClipMirror m(left_arm);
  EXPECT_EQ(m.defined_groups(0.5), group_bit(kGroupRightArm));
  Pose p;
  EXPECT_NO_THROW(m.evaluate(0.5, group_bit(kGroupRightArm), p));
  EXPECT_THROW(m.evaluate(0.5, group_bit(kGroupLeftArm), p), Error);
  EXPECT_EQ(m.mirror_groups(group_bit(kGroupTorso)), group_bit(kGroupTorso));
}

TEST(ClipMirror, RejectsInvalidInput) {
  EXPECT_THROW(ClipMirror(nullptr), Error);
  // A model whose mirror map splits a group: the left hand moved into the torso's group, its
  // counterpart still in the right arm's.
  std::vector<Bodypart> parts = H().bodyparts();
  parts[kLHand].group = kGroupTorso;
  const CharacterModel odd("odd-humanoid", parts, H().group_names(), {});
  KeyframedCurves c;
  c.groups = odd.all_groups();
  c.rotations.resize(odd.bodypart_count());
  c.root = {{0.0, 1.0}, {Vec3(0, 1, 0), Vec3(0, 1, 1)}};
  const auto clip = std::make_shared<const KeyframedPrimitive>(odd, c);
  EXPECT_THROW(ClipMirror{clip}, Error);
}

}  // namespace
}  // namespace shaker::test
