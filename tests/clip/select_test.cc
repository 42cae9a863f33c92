// Clip-select: only the chosen groups; reading any other one is an error.
#include "clip/select.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "core/error.h"

namespace shaker::test {
namespace {

TEST(ClipSelect, ExposesOnlyTheSelectedGroups) {
  const auto base = keyframed_motion(1.0);
  const GroupSet arms = group_bit(kGroupLeftArm) | group_bit(kGroupRightArm);
  const ClipSelect sel(base, arms);
  EXPECT_EQ(sel.defined_groups(0.3), arms);
  EXPECT_FALSE(sel.full_complement(0.3));
  Pose p = H().rest_pose();
  sel.pose(0.3, p);
  const Pose b = pose_of(*base, 0.3);
  EXPECT_EQ(pose_distance(p, b, arms), 0.0);
  EXPECT_EQ(p.rotations[kHead], identity_quat());  // untouched
  EXPECT_EQ(sel.rotation(kRHand, 0.3), b.rotations[kRHand]);
  // Partial operand: the selection of what it lacks is empty at that time.
  const auto legs = keyframed_motion(1.0, 0.125, 0.0, group_bit(kGroupLeftLeg));
  EXPECT_EQ(ClipSelect(legs, arms).defined_groups(0.5), 0u);
}

TEST(ClipSelect, ReadingAnAbsentGroupIsAnError) {
  const auto base = keyframed_motion(1.0);
  const ClipSelect sel(base, group_bit(kGroupLeftArm));
  Pose p;
  try {
    sel.evaluate(0.5, group_bit(kGroupHeadNeck), p);
    FAIL() << "absent group read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(H().group_name(kGroupHeadNeck)), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(sel.rotation(kHead, 0.5), Error);
  EXPECT_THROW(sel.translation(0.5), Error);
  EXPECT_THROW(sel.evaluate(0.5, H().all_groups(), p), Error);
}

TEST(ClipSelect, RejectsInvalidInput) {
  const auto base = keyframed_motion(1.0);
  EXPECT_THROW(ClipSelect(nullptr, group_bit(kGroupLeftArm)), Error);
  EXPECT_THROW(ClipSelect(base, 0), Error);
  EXPECT_THROW(ClipSelect(base, group_bit(kGroupLeftArm) | (1u << 10)), Error);
}

}  // namespace
}  // namespace shaker::test
