// Clip-transition: every geometry meets the predecessor's pose at the start and the
// successor's at the end; pose-to-pose also their velocities; warp keeps the successor's own
// motion with a displacement that eases out; blend eases one motion into the other. And the
// pause: one instant held, the rest played later.
#include "clip/transition.h"

#include <gtest/gtest.h>

#include "clip/hold.h"
#include "clip/pause.h"
#include "clip/pose_blend.h"
#include "clip/time_warp.h"
#include "clip_fixtures.h"
#include "core/error.h"
#include "fixtures/allocation_counter.h"

namespace shaker::test {
namespace {

// The predecessor over [0, 2]; the successor, another phase of motion, over [1, 3].
struct Pair {
  ClipPtr from = keyframed_motion(2.0);
  ClipPtr to = make_time_shift(keyframed_motion(2.0, 0.125, 1.7), 0.0, 1.0);
};

TransitionSpec spec(const Pair& p, TransitionShape shape, TimeInterval i = {1.0, 1.6}) {
  TransitionSpec s;
  s.from = p.from;
  s.to = p.to;
  s.interval = i;
  s.groups = H().all_groups();
  s.shapes.fill(shape);
  return s;
}

TEST(ClipTransition, EveryShapeStartsAtThePredecessorAndEndsAtTheSuccessor) {
  const Pair p;
  for (TransitionShape shape :
       {TransitionShape::kPoseToPose, TransitionShape::kBlend, TransitionShape::kWarp}) {
    const ClipTransition t(spec(p, shape));
    EXPECT_LT(pose_distance(pose_of(t, 1.0), pose_of(*p.from, 1.0)), 1e-9)
        << transition_shape_name(shape);
    EXPECT_LT(pose_distance(pose_of(t, 1.6), pose_of(*p.to, 1.6)), 1e-7)
        << transition_shape_name(shape);
    // Outside its interval it holds its ends.
    EXPECT_LT(pose_distance(pose_of(t, 0.2), pose_of(t, 1.0)), 1e-12);
    EXPECT_LT(pose_distance(pose_of(t, 2.5), pose_of(t, 1.6)), 1e-12);
    // In between it is neither end.
    EXPECT_GT(pose_distance(pose_of(t, 1.3), pose_of(*p.from, 1.0)), 0.01);
    EXPECT_GT(pose_distance(pose_of(t, 1.3), pose_of(*p.to, 1.6)), 0.01);
  }
}

TEST(ClipTransition, PoseToPoseMatchesTheVelocitiesAtBothEnds) {
  const Pair p;
  const ClipTransition t(spec(p, TransitionShape::kPoseToPose));
  const double h = 1e-4;
  for (int b : {0, int(kLBicep), int(kLHand)}) {
    // One-sided differences inside the transition against the operands' own velocities.
    const Quat q0 = t.rotation(b, 1.0), q1 = t.rotation(b, 1.0 + h);
    const Vec3 w0 = quat_log(q1 * glm::conjugate(q0)) / h;
    EXPECT_LT(glm::length(w0 - p.from->angular_velocity(b, 1.0)), 0.02) << b;
    const Quat r0 = t.rotation(b, 1.6 - h), r1 = t.rotation(b, 1.6);
    const Vec3 w1 = quat_log(r1 * glm::conjugate(r0)) / h;
    EXPECT_LT(glm::length(w1 - p.to->angular_velocity(b, 1.6)), 0.02) << b;
  }
  const Vec3 v0 = (t.translation(1.0 + h) - t.translation(1.0)) / h;
  EXPECT_LT(glm::length(v0 - p.from->translation_velocity(1.0)), 0.01);
}

TEST(ClipTransition, AHeldPoseGoesStraightToTheNextWithoutDippingBack) {
  // From a hold to another hold: each curve moves monotonically from one pose to the other (the
  // angle to the goal never grows), which blending a falling action would not do (figure 6-2).
  TransitionSpec s;
  s.from = make_hold(keyframed_motion(1.0), 0.25, {0.0, 2.0});
  s.to = make_hold(keyframed_motion(1.0, 0.125, 2.0), 0.6, {0.0, 3.0});
  s.interval = {1.0, 1.8};
  s.groups = H().all_groups();
  s.shapes.fill(TransitionShape::kPoseToPose);
  const ClipTransition t(s);
  const Pose goal = pose_of(*s.to, 1.8);
  for (int b = 0; b < H().bodypart_count(); ++b) {
    double last = 1e9;
    for (double u = 1.0; u <= 1.8 + 1e-9; u += 0.05) {
      const double a = angle_between(t.rotation(b, u), goal.rotations[b]);
      EXPECT_LE(a, last + 1e-9) << b << " " << u;
      last = a;
    }
  }
}

TEST(ClipTransition, WarpIsTheSuccessorDisplacedByTheStartDifferenceEasingOut) {
  const Pair p;
  const ClipTransition t(spec(p, TransitionShape::kWarp));
  const Pose a = pose_of(*p.from, 1.0), b0 = pose_of(*p.to, 1.0);
  const Pose b = pose_of(*p.to, 1.3), mid = pose_of(t, 1.3);
  for (int k : {kLBicep, kLHand}) {
    const Quat d = a.rotations[k] * glm::conjugate(b0.rotations[k]);
    EXPECT_LT(angle_between(mid.rotations[k], slerp(identity_quat(), d, 0.5) * b.rotations[k]),
              1e-9);
  }
}

TEST(ClipTransition, BlendPlaysThePredecessorsFallingActionIntoTheSuccessor) {
  const Pair p;
  const ClipTransition t(spec(p, TransitionShape::kBlend));
  // Half way the two motions weigh the same: the predecessor at the middle of [1, 2] (its
  // falling action scaled onto the transition) against the successor at 1.3.
  Pose expected;
  blend_poses(H(), H().all_groups(), pose_of(*p.from, 1.5), pose_of(*p.to, 1.3), 0.5, expected);
  EXPECT_LT(pose_distance(pose_of(t, 1.3), expected), 1e-9);
}

TEST(ClipTransition, ShapesArePerGroupAndEvaluationAllocatesNothing) {
  const Pair p;
  TransitionSpec s = spec(p, TransitionShape::kPoseToPose);
  const int arm = H().group_index("Left_Arm");
  s.shapes[arm] = TransitionShape::kWarp;
  const ClipTransition mixed(s);
  const ClipTransition warp(spec(p, TransitionShape::kWarp));
  const ClipTransition hermite(spec(p, TransitionShape::kPoseToPose));
  EXPECT_LT(pose_distance(pose_of(mixed, 1.3), pose_of(warp, 1.3), group_bit(arm)), 1e-12);
  EXPECT_LT(pose_distance(pose_of(mixed, 1.3), pose_of(hermite, 1.3), ~group_bit(arm)), 1e-12);
  Pose out;
  const long before = allocation_count();
  for (double u = 1.0; u <= 1.6; u += 0.1) mixed.evaluate(u, H().all_groups(), out);
  EXPECT_EQ(allocation_count() - before, 0);
}

TEST(ClipTransition, RejectsInvalidInput) {
  const Pair p;
  const auto bad = [&](auto edit) {
    TransitionSpec s = spec(p, TransitionShape::kBlend);
    edit(s);
    return s;
  };
  EXPECT_THROW(ClipTransition(bad([](TransitionSpec& s) { s.from = nullptr; })), Error);
  EXPECT_THROW(ClipTransition(bad([](TransitionSpec& s) { s.to = nullptr; })), Error);
  EXPECT_THROW(ClipTransition(bad([](TransitionSpec& s) { s.interval = {1.0, 1.0}; })), Error);
  EXPECT_THROW(ClipTransition(bad([](TransitionSpec& s) { s.interval = {1.0, NAN}; })), Error);
  EXPECT_THROW(ClipTransition(bad([](TransitionSpec& s) { s.groups = kNoGroups; })), Error);
  EXPECT_THROW(ClipTransition(bad([](TransitionSpec& s) { s.groups = group_bit(30); })), Error);
  EXPECT_THROW(ClipTransition(bad([](TransitionSpec& s) {
                 s.from_source = TimeInterval{2, 2};
               })),
               Error);
  // The predecessor ends where the transition starts: nothing left to blend.
  EXPECT_THROW(ClipTransition(bad([](TransitionSpec& s) { s.interval = {2.0, 2.5}; })), Error);
  const std::shared_ptr<const KeyframedPrimitive> arms_only =
      keyframed_motion(2.0, 0.125, 0.0, group_bit(H().group_index("Left_Arm")));
  EXPECT_THROW(ClipTransition(bad([&](TransitionSpec& s) { s.to = arms_only; })), Error);
}

TEST(ClipPause, HoldsTheInstantThenPlaysTheRestLater) {
  const auto base = keyframed_motion(2.0);
  const ClipPause pause(base, 0.7, 0.5);
  EXPECT_DOUBLE_EQ(pause.interval().start, 0.0);
  EXPECT_DOUBLE_EQ(pause.interval().end, 2.5);
  EXPECT_EQ(pose_distance(pose_of(pause, 0.4), pose_of(*base, 0.4)), 0.0);
  for (double t : {0.7, 0.9, 1.2})
    EXPECT_EQ(pose_distance(pose_of(pause, t), pose_of(*base, 0.7)), 0.0) << t;
  EXPECT_EQ(pose_distance(pose_of(pause, 1.9), pose_of(*base, 1.4)), 0.0);
  EXPECT_DOUBLE_EQ(pause.original_time(2.5), 2.0);
}

TEST(ClipPause, RejectsInvalidInput) {
  const auto base = keyframed_motion(1.0);
  EXPECT_THROW(ClipPause(nullptr, 0.5, 1.0), Error);
  EXPECT_THROW(ClipPause(base, NAN, 1.0), Error);
  EXPECT_THROW(ClipPause(base, 0.5, 0.0), Error);
  EXPECT_THROW(ClipPause(base, 0.5, -1.0), Error);
  EXPECT_THROW(ClipPause(base, 0.5, INFINITY), Error);
}

}  // namespace
}  // namespace shaker::test
