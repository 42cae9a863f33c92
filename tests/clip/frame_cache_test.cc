// Clip-frame-cache: the operand's frames sampled once, every other time read from the operand.
#include "clip/frame_cache.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "clip_fixtures.h"
#include "core/error.h"

namespace shaker::test {
namespace {

// Every rotation and the root, bit for bit.
bool same_bits(const Pose& a, const Pose& b) {
  return std::memcmp(&a.root, &b.root, sizeof(Vec3)) == 0 &&
         std::memcmp(a.rotations.data(), b.rotations.data(),
                     sizeof(Quat) * size_t(H().bodypart_count())) == 0;
}

TEST(ClipFrameCache, FramesAreTheOperandsBitsReadOnce) {
  const auto motion = keyframed_motion(1.0, 0.1);
  const auto counted = std::make_shared<const CountingClip>(motion);
  const ClipFrameCache cache(counted, 0.0, 30.0);
  EXPECT_EQ(cache.frame_count(), 31);  // 0, 1/30, ..., 30/30
  EXPECT_EQ(counted->evaluations, 31);
  for (int f = 0; f <= 30; ++f) {
    const double t = f / 30.0;
    EXPECT_TRUE(same_bits(pose_of(cache, t), pose_of(*motion, t))) << f;
  }
  // One group alone is the operand's too.
  const GroupSet arm = group_bit(H().bodypart(kLHand).group);
  Pose a = H().rest_pose(), b = a;
  cache.evaluate(7 / 30.0, arm, a);
  motion->evaluate(7 / 30.0, arm, b);
  EXPECT_TRUE(same_bits(a, b));
  EXPECT_EQ(counted->evaluations, 31);  // no frame read reached the operand
  EXPECT_EQ(cache.interval().end, 1.0);
  EXPECT_EQ(cache.defined_groups(0.5), motion->defined_groups(0.5));
}

TEST(ClipFrameCache, OtherTimesFallThroughToTheOperand) {
  const auto motion = keyframed_motion(1.0, 0.1);
  const auto counted = std::make_shared<const CountingClip>(motion);
  const ClipFrameCache cache(counted, 0.0, 30.0);
  const BelowLevels below;
  int reads = counted->evaluations;
  for (double t : {0.5 / 30.0, std::nextafter(1.0 / 30.0, 1.0), 0.3000001, -0.0, 1.5, -2.0}) {
    EXPECT_TRUE(same_bits(pose_of(cache, t), pose_of(*motion, t))) << t;
    EXPECT_EQ(counted->evaluations, ++reads) << t;
  }
  Pose p = H().rest_pose();
  cache.evaluate(3 / 30.0, H().all_groups(), p, &below);  // a layered read: the operand's
  EXPECT_EQ(counted->evaluations, ++reads);
  EXPECT_EQ(cache.rotation(kLHand, 0.2), motion->rotation(kLHand, 0.2));
  EXPECT_EQ(cache.translation(0.2), motion->translation(0.2));
}

TEST(ClipFrameCache, FramesFromAnOffsetStartInsideTheInterval) {
  const auto motion = keyframed_motion(1.0, 0.1);
  const auto counted = std::make_shared<const CountingClip>(motion);
  const ClipFrameCache cache(counted, 0.01, 30.0);
  // 0.01 + f/30 for f = 0..29: 0.01 - 1/30 is before the motion, 0.01 + 30/30 after it.
  EXPECT_EQ(cache.frame_count(), 30);
  const int built = counted->evaluations;
  EXPECT_TRUE(same_bits(pose_of(cache, 0.01 + 29 / 30.0), pose_of(*motion, 0.01 + 29 / 30.0)));
  EXPECT_EQ(counted->evaluations, built);
  pose_of(cache, 5 / 30.0);  // a frame of another grid
  EXPECT_EQ(counted->evaluations, built + 1);
}

TEST(ClipFrameCache, RejectsInvalidInput) {
  const auto motion = keyframed_motion(1.0, 0.1);
  EXPECT_THROW(ClipFrameCache(nullptr, 0.0, 30.0), Error);
  EXPECT_THROW(ClipFrameCache(motion, NAN, 30.0), Error);
  EXPECT_THROW(ClipFrameCache(motion, INFINITY, 30.0), Error);
  EXPECT_THROW(ClipFrameCache(motion, 0.0, 0.0), Error);
  EXPECT_THROW(ClipFrameCache(motion, 0.0, -30.0), Error);
  EXPECT_THROW(ClipFrameCache(motion, 0.0, NAN), Error);
  EXPECT_THROW(ClipFrameCache(motion, 0.0, INFINITY), Error);
  // A group the operand does not define is refused at a cached frame as by the operand.
  const GroupSet arm = group_bit(H().bodypart(kLHand).group);
  const ClipFrameCache arm_only(keyframed_motion(1.0, 0.1, 0.0, arm), 0.0, 30.0);
  Pose p = H().rest_pose();
  EXPECT_NO_THROW(arm_only.evaluate(1 / 30.0, arm, p));
  EXPECT_THROW(arm_only.evaluate(1 / 30.0, H().all_groups(), p), Error);
  EXPECT_THROW(arm_only.evaluate(0.5 / 30.0, H().all_groups(), p), Error);
}

}  // namespace
}  // namespace shaker::test
