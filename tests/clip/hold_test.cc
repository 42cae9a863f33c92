// Clip-hold: one instant stretched over an interval.
#include "clip/hold.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "core/error.h"

namespace shaker::test {
namespace {

TEST(ClipHold, HoldsOnePoseOverTheInterval) {
  const auto base = keyframed_motion(1.0);
  const ClipHold hold(base, 0.37, {2.0, 5.0});
  EXPECT_DOUBLE_EQ(hold.interval().start, 2.0);
  EXPECT_DOUBLE_EQ(hold.interval().end, 5.0);
  const Pose held = pose_of(*base, 0.37);
  for (double t : {1.0, 2.0, 3.3, 5.0, 9.0})
    EXPECT_EQ(pose_distance(pose_of(hold, t), held), 0.0) << t;
  EXPECT_EQ(hold.rotation(kLHand, 4.0), held.rotations[kLHand]);
  EXPECT_EQ(hold.translation(2.5), held.root);
  EXPECT_LT(glm::length(hold.translation_velocity(3.0)), 1e-15);
  EXPECT_LT(glm::length(hold.angular_velocity(kLBicep, 3.0)), 1e-15);
}

TEST(ClipHold, RejectsInvalidInput) {
  const auto base = keyframed_motion(1.0);
  EXPECT_THROW(ClipHold(nullptr, 0.0, {0.0, 1.0}), Error);
  EXPECT_THROW(ClipHold(base, NAN, {0.0, 1.0}), Error);
  EXPECT_THROW(ClipHold(base, 0.0, {NAN, 1.0}), Error);
  EXPECT_THROW(ClipHold(base, 0.0, {0.0, INFINITY}), Error);
  EXPECT_THROW(ClipHold(base, 0.0, {1.0, 0.5}), Error);
  EXPECT_NO_THROW(ClipHold(base, 0.0, {1.0, 1.0}));
}

}  // namespace
}  // namespace shaker::test
