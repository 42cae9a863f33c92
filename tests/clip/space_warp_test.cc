// Clip-space-warp: keys hit exactly, tangent modes of figures 4.2-4.3, close keys, restriction
// to groups, invalid keys.
#include "clip/space_warp.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "core/error.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::test {
namespace {

TEST(ClipSpaceWarp, HitsEveryKeyExactly) {
  const auto base = keyframed_motion(1.0);
  const auto other = keyframed_motion(1.0, 0.125, 1.7);
  const Pose target = pose_of(*other, 0.55);
  const Quat forearm = quat_exp(Vec3(1.1, 0.2, 0.0));
  const Quat thigh_d = quat_exp(Vec3(0.0, 0.0, -0.4));
  const Vec3 root_at = Vec3(0.3, 1.1, 0.2);
  SpaceWarpKeys keys;
  keys.zero(H(), 0.0, H().all_groups())
      .pose(H(), 0.55, target, H().all_groups())
      .zero(H(), 1.0, H().all_groups())
      .rotation(kLForearm, 0.2, forearm)
      .rotation_displacement(kRThigh, 0.8, thigh_d)
      .translation(0.3, root_at);
  const ClipSpaceWarp warp(base, keys);
  EXPECT_LT(pose_distance(pose_of(warp, 0.55), target), 1e-12);
  EXPECT_LT(angle_between(warp.rotation(kLForearm, 0.2), forearm), 1e-12);
  EXPECT_LT(angle_between(warp.rotation(kRThigh, 0.8), thigh_d * base->rotation(kRThigh, 0.8)),
            1e-12);
  EXPECT_LT(glm::length(warp.translation(0.3) - root_at), 1e-12);
  EXPECT_LT(pose_distance(pose_of(warp, 0.0), pose_of(*base, 0.0)), 1e-12);
  EXPECT_LT(pose_distance(pose_of(warp, 1.0), pose_of(*base, 1.0)), 1e-12);
  // Between keys the warp really displaces, and evaluate agrees with the per-curve reads.
  const Pose mid = pose_of(warp, 0.4);
  EXPECT_GT(pose_distance(mid, pose_of(*base, 0.4)), 0.05);
  for (int b = 0; b < H().bodypart_count(); ++b)
    EXPECT_LT(angle_between(mid.rotations[b], warp.rotation(b, 0.4)), 1e-15);
  EXPECT_LT(glm::length(mid.root - warp.translation(0.4)), 1e-15);
}

// Figure 4.2: a foot flush with the floor, raised 0.3 m at t = 2 by root keys 0, 0, 0.3, 0, 0.
double lowest_sole(WarpTangents middle_mode) {
  const CharacterModel& h = H();
  KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  c.root = {{0.0, 4.0}, {h.bodypart(0).offset, h.bodypart(0).offset}};
  const auto base = std::make_shared<const KeyframedPrimitive>(h, c);
  SpaceWarpKeys keys;
  for (double t : {0.0, 1.0, 3.0, 4.0}) keys.zero_translation(t);
  keys.translation_displacement(2.0, Vec3(0.0, 0.3, 0.0), middle_mode);
  const ClipSpaceWarp warp(base, keys);
  const Vec3 sole(0.0, -0.07, 0.0);  // below the ankle, in the foot's frame
  EXPECT_NEAR(world_point(h, pose_of(*base, 2.0), kLFoot, sole).y, 0.0, 1e-9);
  EXPECT_NEAR(world_point(h, pose_of(warp, 2.0), kLFoot, sole).y, 0.3, 1e-9);
  double lowest = 1e9;
  for (int i = 0; i <= 4000; ++i)
    lowest = std::min(lowest, world_point(h, pose_of(warp, i * 1e-3), kLFoot, sole).y);
  return lowest;
}

TEST(ClipSpaceWarp, SmoothModeUndershootsAsFigure42) {
  // C1 Catmull-Rom: the neighbour key's tangent 0.3 m / 2 s dips the zero segment before it by
  // 4/27 of that (at two thirds of the segment).
  EXPECT_NEAR(lowest_sole(WarpTangents::kSmooth), -0.15 * 4.0 / 27.0, 1e-6);
}

TEST(ClipSpaceWarp, G1AndBrokenModesRemoveTheUndershoot) {
  EXPECT_GE(lowest_sole(WarpTangents::kG1), -1e-12);
  EXPECT_GE(lowest_sole(WarpTangents::kBroken), -1e-12);
}

TEST(ClipSpaceWarp, G1KeepsOutsideTangentDirection) {
  // A rising ramp of keys; the G1 key's neighbours keep their slope direction on both sides,
  // scaled by g1_scale on the inside.
  const auto base = keyframed_motion(1.0);
  SpaceWarpKeys keys;
  keys.translation_displacement(0.0, Vec3(0.0))
      .translation_displacement(0.25, Vec3(0.1, 0, 0))
      .translation_displacement(0.5, Vec3(0.5, 0, 0), WarpTangents::kG1)
      .translation_displacement(0.75, Vec3(0.3, 0, 0))
      .translation_displacement(1.0, Vec3(0.4, 0, 0));
  SpaceWarpOptions opt;
  opt.g1_scale = 0.5;
  const ClipSpaceWarp warp(base, keys, opt);
  const double h = 1e-7;
  auto slope = [&](double t0, double t1) {
    return (warp.translation_displacement(t1).x - warp.translation_displacement(t0).x) / (t1 - t0);
  };
  // Key at 0.25: outside slope is the chord 0 -> 0.75 (0.3 / 0.75 = 0.4), inside half of it.
  EXPECT_NEAR(slope(0.25 - h, 0.25), 0.4, 1e-5);
  EXPECT_NEAR(slope(0.25, 0.25 + h), 0.2, 1e-5);
}

TEST(ClipSpaceWarp, KeysCloserThanThreeFramesInterpolateLinearly) {
  const auto base = keyframed_motion(1.0);
  auto quarter = [&](double fps) {
    SpaceWarpKeys keys;
    keys.translation_displacement(0.0, Vec3(0.0))
        .translation_displacement(0.4, Vec3(0.0, 0.0, 0.0))
        .translation_displacement(0.6, Vec3(0.0, 1.0, 0.0))
        .translation_displacement(1.0, Vec3(0.0, 3.0, 0.0));
    SpaceWarpOptions opt;
    opt.fps = fps;
    return ClipSpaceWarp(base, keys, opt).translation_displacement(0.45).y;
  };
  EXPECT_NEAR(quarter(10.0), 0.25, 1e-15);           // 0.2 s < 3 frames at 10 fps: linear
  EXPECT_GT(std::fabs(quarter(30.0) - 0.25), 0.01);  // 0.2 s = 6 frames at 30 fps: cubic
}

TEST(ClipSpaceWarp, RestrictedToGroups) {
  const auto base = keyframed_motion(1.0);
  SpaceWarpKeys keys;
  keys.rotation(kLForearm, 0.5, quat_exp(Vec3(1.0, 0, 0)));
  keys.zero(H(), 0.0, group_bit(kGroupLeftArm));
  SpaceWarpOptions opt;
  opt.only_groups = group_bit(kGroupLeftArm);
  const ClipSpaceWarp warp(base, keys, opt);
  const Pose w = pose_of(warp, 0.4), b = pose_of(*base, 0.4);
  EXPECT_EQ(pose_distance(w, b, H().all_groups() & ~group_bit(kGroupLeftArm)), 0.0);
  EXPECT_GT(angle_between(w.rotations[kLForearm], b.rotations[kLForearm]), 0.1);
  SpaceWarpKeys head;
  head.rotation(kHead, 0.5, identity_quat());
  EXPECT_THROW(ClipSpaceWarp(base, head, opt), Error);
  SpaceWarpKeys root;
  root.translation(0.5, Vec3(0.0));
  EXPECT_THROW(ClipSpaceWarp(base, root, opt), Error);
}

TEST(ClipSpaceWarp, BuilderRemovesKeysAtATime) {
  SpaceWarpKeys keys;
  keys.zero(H(), 0.0, H().all_groups()).pose(H(), 0.5, H().rest_pose(), H().all_groups());
  EXPECT_EQ(keys.root.size(), 2u);
  EXPECT_EQ(keys.rotations[kRToes].size(), 2u);
  keys.remove_at(0.5);
  EXPECT_EQ(keys.root.size(), 1u);
  EXPECT_EQ(keys.rotations[kRToes].size(), 1u);
  keys.remove_at(0.0);
  EXPECT_TRUE(keys.empty());
  // No keys: the operand unchanged.
  const auto base = keyframed_motion(1.0);
  EXPECT_EQ(pose_distance(pose_of(ClipSpaceWarp(base, keys), 0.3), pose_of(*base, 0.3)), 0.0);
}

TEST(ClipSpaceWarp, RejectsInvalidInput) {
  const auto base = keyframed_motion(1.0);
  SpaceWarpKeys ok;
  ok.rotation(kHead, 0.5, identity_quat());
  EXPECT_THROW(ClipSpaceWarp(nullptr, ok), Error);
  EXPECT_THROW(SpaceWarpKeys().rotation(-1, 0.0, identity_quat()), Error);
  EXPECT_THROW(SpaceWarpKeys().rotation(kMaxBodyparts, 0.0, identity_quat()), Error);
  SpaceWarpKeys beyond;
  beyond.rotation(30, 0.5, identity_quat());  // the humanoid has 21 bodyparts
  EXPECT_THROW(ClipSpaceWarp(base, beyond), Error);
  SpaceWarpKeys twice;
  twice.rotation(kHead, 0.5, identity_quat()).rotation_displacement(kHead, 0.5, identity_quat());
  EXPECT_THROW(ClipSpaceWarp(base, twice), Error);
  SpaceWarpKeys twice_root;
  twice_root.translation(0.5, Vec3(0.0)).zero_translation(0.5);
  EXPECT_THROW(ClipSpaceWarp(base, twice_root), Error);
  SpaceWarpKeys nan_time;
  nan_time.rotation(kHead, NAN, identity_quat());
  EXPECT_THROW(ClipSpaceWarp(base, nan_time), Error);
  SpaceWarpKeys nan_root_time;
  nan_root_time.translation(INFINITY, Vec3(0.0));
  EXPECT_THROW(ClipSpaceWarp(base, nan_root_time), Error);
  SpaceWarpKeys not_unit;
  not_unit.rotation(kHead, 0.5, Quat(1.0, 1.0, 0.0, 0.0));
  EXPECT_THROW(ClipSpaceWarp(base, not_unit), Error);
  SpaceWarpKeys nan_root;
  nan_root.translation(0.5, Vec3(NAN, 0, 0));
  EXPECT_THROW(ClipSpaceWarp(base, nan_root), Error);
  SpaceWarpOptions fps0;
  fps0.fps = 0.0;
  EXPECT_THROW(ClipSpaceWarp(base, ok, fps0), Error);
  SpaceWarpOptions g0, g2;
  g0.g1_scale = 0.0;
  g2.g1_scale = 1.5;
  EXPECT_THROW(ClipSpaceWarp(base, ok, g0), Error);
  EXPECT_THROW(ClipSpaceWarp(base, ok, g2), Error);
  SpaceWarpOptions unknown;
  unknown.only_groups = 1u << 15;
  EXPECT_THROW(ClipSpaceWarp(base, ok, unknown), Error);
  // A desired key where the operand lacks the curve.
  const auto arms = keyframed_motion(1.0, 0.125, 0.0, group_bit(kGroupLeftArm));
  EXPECT_THROW(ClipSpaceWarp(arms, ok), Error);
  EXPECT_NO_THROW(ClipSpaceWarp(base, ok));
}

}  // namespace
}  // namespace shaker::test
