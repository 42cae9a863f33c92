// Faults that CMU trials outside the shared set showed on import, each reproduced on a shared
// trial edited in memory (tests/io/edited_trials.h): End Sites zeroed by a re-export, a skeleton
// without toe joints, a Daz head whose only children are its eyes, the 3dsMax release's arms, a
// rig that faces another way, and synthetic rest frames of any naming convention.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "edited_trials.h"
#include "io/import_bvh.h"
#include "io/rest_alignment.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

using test::shared_trial;

#define REQUIRE_SHARED_TRIALS()       \
  if (!test::shared_trials_present()) \
  GTEST_SKIP() << "no shared trials at " << test::shared_cmu_dir()

ImportedMotion import(const BvhMotion& m, const std::string& trial = "") {
  ImportOptions o;
  o.source_fps = test::shared_trial_fps(trial);
  return import_bvh(m, humanoid(), o);
}

RestAlignment alignment_of(const BvhMotion& m) {
  return rest_alignment(m, bind_joint_map(recognise_joint_map(m), m, humanoid()), humanoid());
}

double max_clamp(const ImportedMotion& m, int bodypart) {
  return m.report.clamping[bodypart].max_degrees;
}

// A segment aligned from its child joint does not care what the End Sites say.
TEST(RestAlignment, ZeroedEndSitesChangeNoSegmentAlignedFromAJoint) {
  REQUIRE_SHARED_TRIALS();
  for (const std::string trial : {"07_01", "131_01", "16_01", "13_11"}) {
    BvhMotion edited = shared_trial(trial);
    const RestAlignment before = alignment_of(edited);
    test::zero_end_sites(edited);
    const RestAlignment after = alignment_of(edited);
    int compared = 0;
    for (int b = 0; b < humanoid().bodypart_count(); ++b) {
      if (before.from[b] != AlignedFrom::kChildJoint) continue;
      EXPECT_EQ(after.from[b], AlignedFrom::kChildJoint) << trial << " " << b;
      EXPECT_EQ(before.rotation[b], after.rotation[b]) << trial << " " << b;
      ++compared;
    }
    EXPECT_GE(compared, 14) << trial;
  }
}

// The Daz skeleton has no toe joints: its feet point along their End Sites. Zeroed (as a
// re-export writes them), the feet have no direction and no ball point; they keep the shin's
// alignment and the source's own orientation instead of being pitched to a ball that is the
// ankle (53 degrees of clamping in 284 of 416 frames before).
TEST(RestAlignment, FeetWithoutToesOrEndSitesKeepTheSourceOrientation) {
  REQUIRE_SHARED_TRIALS();
  BvhMotion edited = shared_trial("13_11");
  test::zero_end_sites(edited);
  const RestAlignment a = alignment_of(edited);
  EXPECT_EQ(a.from[kLFoot], AlignedFrom::kParent);
  EXPECT_EQ(a.residual_degrees[kLFoot], -1.0);
  const ImportedMotion m = import(edited);
  const ImportedMotion original = import(shared_trial("13_11"));
  for (const int foot : {kLFoot, kRFoot}) {
    EXPECT_LE(max_clamp(m, foot), 15.0) << foot;
    EXPECT_LE(max_clamp(m, foot), max_clamp(original, foot) + 1.0) << foot;
  }
}

// A Daz head's children are its eyes, 45 degrees forward of the head joint: not the head's
// continuation, so the head keeps the neck's alignment, and the report says how far off they are.
TEST(RestAlignment, ALeafIsNotAlignedToDescendantsThatTurnAway) {
  REQUIRE_SHARED_TRIALS();
  const RestAlignment daz = alignment_of(shared_trial("13_11"));
  EXPECT_EQ(daz.from[kHead], AlignedFrom::kParent);
  EXPECT_NEAR(daz.residual_degrees[kHead], 29.0, 0.5);
  EXPECT_EQ(daz.rotation[kHead], daz.rotation[kNeck]);
  // Hands follow their fingers (joints, not the thumb's End Site beside them).
  EXPECT_EQ(daz.from[kLHand], AlignedFrom::kDescendants);
  const RestAlignment max = alignment_of(shared_trial("131_01"));
  EXPECT_EQ(max.from[kRHand], AlignedFrom::kDescendants);
  EXPECT_LT(angle_between(max.rotation[kRHand], max.rotation[kRForearm]) * kRadToDeg, 0.01);
  // A CMU head follows its End Site, 11 degrees from the neck's line.
  const RestAlignment cmu = alignment_of(shared_trial("07_01"));
  EXPECT_EQ(cmu.from[kHead], AlignedFrom::kDescendants);
  EXPECT_EQ(cmu.residual_degrees[kHead], 0.0);
}

// The root turns about the vertical so that the hip lines agree: a rig at rest facing +X.
TEST(RestAlignment, ARigFacingAnotherWayTurnsTheRoot) {
  REQUIRE_SHARED_TRIALS();
  BvhMotion turned = shared_trial("07_01");
  const Quat quarter = axis_angle(Vec3(0, 1, 0), kPi / 2);
  for (BvhJoint& j : turned.joints) j.offset = quarter * j.offset;
  const RestAlignment a = alignment_of(turned);
  EXPECT_LT(angle_between(a.rotation[kWaist], quarter) * kRadToDeg, 1e-9);
  EXPECT_EQ(alignment_of(shared_trial("07_01")).rotation[kWaist], identity_quat());
}

// The 3dsMax release moves the forearm's twist into the elbow and the hand into the wrist;
// driving our forearm from its wrist clamped it by up to 179.7 degrees.
TEST(JointMap, The3dsMaxReleaseDrivesTheForearmFromTheElbow) {
  REQUIRE_SHARED_TRIALS();
  const ImportedMotion m = import(shared_trial("131_01"));
  EXPECT_EQ(m.report.map_name, "cgspeed-3dsmax");
  EXPECT_LE(max_clamp(m, kLForearm), 15.0);
  EXPECT_LE(max_clamp(m, kRForearm), 15.0);
}

// Synthetic rest frames by content: every joint near its zero rotation and a jump to frame 1.
// The Daz trial 13_11 starts in its rest pose too (every joint at zero, the root unturned, then
// 7.8 degrees of root turn in one frame) and eases out of it over four frames, each moving its
// joints ten times faster than the capture does.
TEST(RestFrame, EveryTPoseAndNoCaptureIsRecognised) {
  REQUIRE_SHARED_TRIALS();
  for (const std::string& trial : test::shared_trials()) {
    const bool synthetic = trial != "131_01" && trial != "16_01" && trial != "16_11";
    BvhMotion m = shared_trial(trial);
    EXPECT_EQ(synthetic_lead_in_frames(m), synthetic ? (trial == "13_11" ? 5 : 1) : 0) << trial;
    if (!synthetic) continue;
    for (int f = 0; f < synthetic_lead_in_frames(m); ++f) test::drop_frame(m, 0);
    EXPECT_FALSE(has_synthetic_first_frame(m)) << trial << " without its lead-in";
  }
}

TEST(RestFrame, ARestFramePutInFrontOfAnyNamingIsRecognised) {
  REQUIRE_SHARED_TRIALS();
  for (const std::string trial : {"131_01", "13_11", "16_01", "16_11"}) {
    BvhMotion m = shared_trial(trial);
    test::prepend_rest_frame(m, 39.0);  // the Daz trial's root pop
    EXPECT_TRUE(has_synthetic_first_frame(m)) << trial;
    const ImportedMotion imported = import(m, trial);
    EXPECT_TRUE(imported.report.dropped_first_frame) << trial;
    EXPECT_EQ(imported.report.source_frames, m.frame_count);
  }
}

// Content, not the cgspeed converter's exact numbers: a T-pose with every channel off its whole
// degree still is one; the captured frame after it is not.
TEST(RestFrame, ANoisyTPoseIsRecognisedAndACapturedFrameIsNot) {
  REQUIRE_SHARED_TRIALS();
  BvhMotion m = shared_trial("07_01");
  for (int c = 3; c < m.channel_count; ++c) m.values[size_t(c)] += 0.37;
  EXPECT_TRUE(has_synthetic_first_frame(m));
  // The first captured frame twice: no jump.
  test::drop_frame(m, 0);
  m.values.insert(m.values.begin(), m.values.begin(), m.values.begin() + m.channel_count);
  ++m.frame_count;
  EXPECT_FALSE(has_synthetic_first_frame(m));
  // A rest frame that flows into the motion (no jump) is kept.
  BvhMotion still = shared_trial("131_01");
  test::prepend_rest_frame(still, 0.0);
  for (int i = 0; i < still.channel_count; ++i)
    still.values[size_t(still.channel_count + i)] = still.values[size_t(i)];
  EXPECT_FALSE(has_synthetic_first_frame(still));
}

}  // namespace
}  // namespace shaker
