// Base motions become clips whose values at the keys (and frames) are the file's values.
#include "style/base_motion_clip.h"

#include <gtest/gtest.h>

#include "clip/keyframed_primitive.h"
#include "clip/sampled_primitive.h"
#include "skeleton/forward_kinematics.h"
#include "style_test_util.h"

namespace shaker {
namespace {

const std::string kCheckWatch = SHAKER_SOURCE_DIR "/styles/check-watch/default.style";

Quat deg(const CharacterModel& h, int part, std::vector<double> d) {
  return joint_value_rotation(h, part, d);
}

void expect_same_rotation(const Quat& a, const Quat& b, const char* what) {
  EXPECT_LT(angle_between(a, b), 1e-9) << what;
}

TEST(BaseMotionClip, KeyframedClipHitsEveryKey) {
  const CharacterModel& h = humanoid();
  const Style s = load_style(kCheckWatch, h);
  const BaseMotion& b = s.base_motions[0];
  const ClipPtr clip = base_motion_clip(b, h);
  ASSERT_NE(dynamic_cast<const KeyframedPrimitive*>(clip.get()), nullptr);
  EXPECT_EQ(clip->interval().start, 0.0);
  EXPECT_EQ(clip->interval().end, 3.0);
  EXPECT_EQ(clip->defined_groups(1.0), h.all_groups());
  for (const PoseKey& k : b.keys) {
    for (const JointValue& j : k.joints) {
      expect_same_rotation(clip->rotation(j.bodypart, k.time),
                           joint_value_rotation(h, j.bodypart, j.dofs),
                           h.bodypart(j.bodypart).name.c_str());
    }
  }
  // Values at the key-times, written out: look (1.1 s) and the head's settle at 1.7 s.
  expect_same_rotation(clip->rotation(kLBicep, 1.1), deg(h, kLBicep, {-46, -34, 18}), "bicep");
  expect_same_rotation(clip->rotation(kLForearm, 1.1), deg(h, kLForearm, {-92, -72}), "forearm");
  expect_same_rotation(clip->rotation(kHead, 1.7), deg(h, kHead, {8, 26, 1}), "head");
  // A ball joint's keyed DOFs come back from the clip's quaternion.
  double d[3];
  joint_from_quat(h.bodypart(kLBicep).joint, clip->rotation(kLBicep, 2.3), d);
  EXPECT_NEAR(d[0] * kRadToDeg, -46.0, 1e-9);
  EXPECT_NEAR(d[1] * kRadToDeg, -34.0, 1e-9);
  EXPECT_NEAR(d[2] * kRadToDeg, 18.0, 1e-9);
  // The root, keyed once, holds; bodyparts never keyed stay at rest.
  for (double t : {0.0, 1.3, 3.0}) {
    const Vec3 r = clip->translation(t);
    EXPECT_EQ(r, Vec3(0, 1, 0));
    expect_same_rotation(clip->rotation(kRBicep, t), identity_quat(), "right arm");
    expect_same_rotation(clip->rotation(kLShin, t), identity_quat(), "left knee");
  }
}

TEST(BaseMotionClip, SampledClipHitsEveryFrame) {
  const CharacterModel& h = humanoid();
  BaseMotion b;
  b.name = "nod";
  b.fps = 10;
  b.key_times = {{"start", 0.0}, {"end", 0.2}};
  b.sampled.channels = {kWaist, kNeck, kRShin};
  b.sampled.frames = {{0, 1, 0, 0, 0, 0, 0, 0, 0},
                      {0.1, 1, 0, 0, 90, 0, 20, -10, 30},
                      {0.2, 0.9, 0, 0, 0, 0, 40, 0, 60}};
  const ClipPtr clip = base_motion_clip(b, h);
  ASSERT_NE(dynamic_cast<const SampledPrimitive*>(clip.get()), nullptr);
  EXPECT_NEAR(clip->interval().end, 0.2, 1e-15);
  EXPECT_EQ(clip->translation(0.1), Vec3(0.1, 1, 0));
  EXPECT_NEAR(clip->translation(0.2).y, 0.9, 1e-15);
  expect_same_rotation(clip->rotation(kWaist, 0.1), axis_angle(Vec3(0, 1, 0), kPi / 2), "waist");
  expect_same_rotation(clip->rotation(kNeck, 0.1), deg(h, kNeck, {20, -10}), "neck");
  expect_same_rotation(clip->rotation(kRShin, 0.2), axis_angle(Vec3(1, 0, 0), kPi / 3), "knee");
  // Between frames: slerp, so the knee is half way at 0.15 s.
  expect_same_rotation(clip->rotation(kRShin, 0.15), axis_angle(Vec3(1, 0, 0), 45 * kDegToRad),
                       "knee half way");
  EXPECT_NEAR(clip->translation(0.05).x, 0.05, 1e-15);
  expect_same_rotation(clip->rotation(kLBicep, 0.1), identity_quat(), "not a channel");
}

TEST(BaseMotionClip, FrameFromPoseInvertsTheConversion) {
  const CharacterModel& h = humanoid();
  Pose p = h.rest_pose();
  p.root = Vec3(0.3, 0.95, -0.2);
  p.rotations[kWaist] = quat_exp(Vec3(0.1, 0.7, -0.05));
  p.rotations[kLBicep] = deg(h, kLBicep, {-30, -60, 40});
  p.rotations[kRForearm] = deg(h, kRForearm, {-80, 25});
  p.rotations[kLShin] = deg(h, kLShin, {35});
  const std::vector<int> channels = all_channels(h);
  const std::vector<double> f = frame_from_pose(h, p, channels);
  ASSERT_EQ(f.size(), size_t(h.dof_count()));
  EXPECT_NEAR(f[size_t(h.first_dof(kLShin))], 35.0, 1e-9);
  EXPECT_NEAR(f[size_t(h.first_dof(kLBicep)) + 2], 40.0, 1e-9);
  BaseMotion b;
  b.name = "still";
  b.sampled.channels = channels;
  b.sampled.frames = {f};
  const ClipPtr clip = base_motion_clip(b, h);
  Pose q = h.rest_pose();
  clip->pose(0.0, q);
  EXPECT_LT(glm::length(q.root - p.root), 1e-12);
  for (int i = 0; i < h.bodypart_count(); ++i) {
    expect_same_rotation(q.rotations[i], p.rotations[i], h.bodypart(i).name.c_str());
  }
}

TEST(BaseMotionClip, RejectsBaseMotionsThatDoNotFitTheModel) {
  const CharacterModel& h = humanoid();
  BaseMotion b;
  b.name = "bad";
  EXPECT_THROW(base_motion_clip(b, h), Error);  // neither keys nor frames
  b.keys = {{0.0, {{kLBicep, {0, 0}}}, {}}};
  EXPECT_THROW(base_motion_clip(b, h), Error);  // a ball joint needs 3 values
  b.keys = {{0.0, {{99, {0}}}, {}}};
  EXPECT_THROW(base_motion_clip(b, h), Error);
  b.keys = {{0.0, {{kLShin, {10}}}, {}}, {0.0, {{kLShin, {20}}}, {}}};
  EXPECT_THROW(base_motion_clip(b, h), Error);  // non-increasing times, from the clip itself
}

}  // namespace
}  // namespace shaker
