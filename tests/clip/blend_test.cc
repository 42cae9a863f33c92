// Clip-blend: weights 0 and 1 reproduce the operands, the Hermite weight curve in between, and
// operands defining different groups.
#include "clip/blend.h"

#include <gtest/gtest.h>

#include "clip/pivot.h"
#include "clip/time_warp.h"
#include "clip_fixtures.h"
#include "core/error.h"
#include "skeleton/rigid_body.h"

namespace shaker::test {
namespace {

TEST(ClipBlend, EndsReproduceTheOperands) {
  const auto a = keyframed_motion(1.0);
  const auto b = make_time_shift(keyframed_motion(1.0, 0.125, 1.3), 0.0, 0.6);  // [0.6, 1.6]
  const ClipBlend blend(a, b);
  EXPECT_DOUBLE_EQ(blend.region().start, 0.6);
  EXPECT_DOUBLE_EQ(blend.region().end, 1.0);
  EXPECT_DOUBLE_EQ(blend.interval().start, 0.0);
  EXPECT_DOUBLE_EQ(blend.interval().end, 1.6);
  for (double t : {0.0, 0.3, 0.6})  // weight 0
    EXPECT_EQ(pose_distance(pose_of(blend, t), pose_of(*a, t)), 0.0) << t;
  for (double t : {1.0, 1.2, 1.6})  // weight 1
    EXPECT_EQ(pose_distance(pose_of(blend, t), pose_of(*b, t)), 0.0) << t;
  // Mid-region: ease-in/out weight 1/2, so every rotation is the slerp midpoint.
  EXPECT_DOUBLE_EQ(blend.weight(0.8), 0.5);
  EXPECT_NEAR(blend.weight(0.7), 0.15625, 1e-15);  // 3 s^2 - 2 s^3 at s = 1/4
  const Pose m = pose_of(blend, 0.8), pa = pose_of(*a, 0.8), pb = pose_of(*b, 0.8);
  for (int p = 0; p < H().bodypart_count(); ++p) {
    const double whole = angle_between(pa.rotations[p], pb.rotations[p]);
    EXPECT_NEAR(angle_between(pa.rotations[p], m.rotations[p]), 0.5 * whole, 1e-12);
  }
  EXPECT_LT(glm::length(m.root - 0.5 * (pa.root + pb.root)), 1e-15);
}

TEST(ClipBlend, LinearWeightAndExplicitRegion) {
  const auto a = keyframed_motion(1.0), b = keyframed_motion(1.0, 0.125, 2.0);
  BlendOptions o;
  o.start = 0.2;
  o.end = 0.6;
  o.start_slope = o.end_slope = 1.0;  // a linear ramp
  const ClipBlend blend(a, b, o);
  EXPECT_NEAR(blend.weight(0.3), 0.25, 1e-15);
  EXPECT_EQ(pose_distance(pose_of(blend, 0.1), pose_of(*a, 0.1)), 0.0);
  EXPECT_EQ(pose_distance(pose_of(blend, 0.7), pose_of(*b, 0.7)), 0.0);
}

TEST(ClipBlend, OperandsWithDifferentGroups) {
  const auto full = keyframed_motion(1.0);
  const auto arm = keyframed_motion(1.0, 0.125, 1.0, group_bit(kGroupRightArm));
  BlendOptions o;
  o.start = 0.2;
  o.end = 0.6;
  const ClipBlend blend(full, arm, o);
  EXPECT_EQ(blend.defined_groups(0.1), H().all_groups());
  EXPECT_EQ(blend.defined_groups(0.4), H().all_groups());  // the union inside the region
  EXPECT_EQ(blend.defined_groups(0.8), group_bit(kGroupRightArm));
  const Pose p = pose_of(blend, 0.4), f = pose_of(*full, 0.4);
  // Groups only the first defines come from it unchanged; the right arm is blended.
  EXPECT_EQ(pose_distance(p, f, H().all_groups() & ~group_bit(kGroupRightArm)), 0.0);
  EXPECT_GT(angle_between(p.rotations[kRBicep], f.rotations[kRBicep]), 1e-3);
  Pose q;
  EXPECT_THROW(blend.evaluate(0.8, group_bit(kGroupHeadNeck), q), Error);
}

// Blending two pivots of one clip evaluates it once; the result equals the general path (two
// evaluations of two separate but identical clips).
TEST(ClipBlend, BlendOfTwoPivotsOfOneClip) {
  const auto x = keyframed_motion(1.0), y = keyframed_motion(1.0);
  const Quat r1 = axis_angle(Vec3(0, 1, 0), 0.3), r2 = axis_angle(Vec3(0, 1, 0), 1.2);
  const Vec3 at(0.5, 0.0, 1.0), to(2.0, 0.0, -1.0);
  BlendOptions o;
  o.start = 0.2;
  o.end = 0.7;
  const ClipBlend shared(make_pivot(x, at, r1, to), make_pivot(x, at, r2, to), o);
  const ClipBlend general(make_pivot(x, at, r1, to), make_pivot(y, at, r2, to), o);
  for (double t : {0.1, 0.3, 0.45, 0.6, 0.9}) {
    EXPECT_LT(pose_distance(pose_of(shared, t), pose_of(general, t)), 1e-12) << t;
    Pose a, b;
    shared.evaluate(t, group_bit(kGroupLeftArm), a);
    general.evaluate(t, group_bit(kGroupLeftArm), b);
    EXPECT_LT(pose_distance(a, b, group_bit(kGroupLeftArm)), 1e-12);
  }
  // Mid-blend the facing is really between the two.
  const double turn = angle_between(shared.rotation(0, 0.45), x->rotation(0, 0.45));
  EXPECT_GT(turn, 0.35);
  EXPECT_LT(turn, 1.15);
}

// Any operator may declare itself a rigid view of its operand (Clip::rigid_view), not only the
// pivot: a blend of two views of one clip reads that clip once.
class Turned final : public Clip {
 public:
  Turned(ClipPtr clip, RootTransform turn)
      : Clip(clip->model()), clip_(std::move(clip)), turn_(turn) {}
  TimeInterval interval() const override { return clip_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below) const override {
    return clip_->defined_groups(t, below);
  }
  void evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const override {
    clip_->evaluate(t, groups, out, below);
    if (has_group(groups, root_group(model()))) turn_.apply(out);
  }
  std::optional<RigidView> rigid_view() const override { return RigidView{clip_.get(), turn_}; }

 private:
  ClipPtr clip_;
  RootTransform turn_;
};

TEST(ClipBlend, ReadsTheOperandOfTwoRigidViewsOnce) {
  const auto x = std::make_shared<const CountingClip>(keyframed_motion(1.0));
  const auto y = std::make_shared<const CountingClip>(keyframed_motion(1.0));
  const RootTransform turn{Vec3(0.5, 0.0, 1.0), axis_angle(Vec3(0, 1, 0), 1.2), Vec3(2, 0, -1)};
  BlendOptions o;
  o.start = 0.2;
  o.end = 0.7;
  const ClipBlend mixed_kinds(make_pivot(x, Vec3(0.0), axis_angle(Vec3(0, 1, 0), 0.3), Vec3(0.0)),
                              std::make_shared<const Turned>(x, turn), o);
  const ClipBlend two_clips(make_pivot(x, Vec3(0.0), axis_angle(Vec3(0, 1, 0), 0.3), Vec3(0.0)),
                            std::make_shared<const Turned>(y, turn), o);
  Pose p;
  mixed_kinds.pose(0.45, p);
  EXPECT_EQ(x->evaluations, 1);
  const Pose shared = p;
  two_clips.pose(0.45, p);
  EXPECT_EQ(x->evaluations, 2);
  EXPECT_EQ(y->evaluations, 1);
  EXPECT_LT(pose_distance(shared, p), 1e-12);
  // Outside the blend region one operand alone plays, read once as ever.
  mixed_kinds.pose(0.9, p);
  EXPECT_EQ(x->evaluations, 3);
}

TEST(ClipBlend, RejectsInvalidInput) {
  const auto a = keyframed_motion(1.0);
  const auto late = make_time_shift(keyframed_motion(1.0), 0.0, 2.0);
  EXPECT_THROW(ClipBlend(nullptr, a), Error);
  EXPECT_THROW(ClipBlend(a, nullptr), Error);
  EXPECT_THROW(ClipBlend(a, late), Error);  // no overlap
  static const CharacterModel ball = make_ball("ball", 0.1, 0.5);
  KeyframedCurves c;
  c.groups = ball.all_groups();
  c.rotations.resize(1);
  c.root = {{0.0, 1.0}, {Vec3(0.0), Vec3(1.0)}};
  EXPECT_THROW(ClipBlend(a, std::make_shared<const KeyframedPrimitive>(ball, c)), Error);
  auto with = [&](auto edit) {
    BlendOptions o;
    edit(o);
    return o;
  };
  EXPECT_THROW(ClipBlend(a, a, with([](auto& o) { o.start = -0.5; })), Error);
  EXPECT_THROW(ClipBlend(a, a, with([](auto& o) { o.end = 1.5; })), Error);
  EXPECT_THROW(ClipBlend(a, a, with([](auto& o) { o.start = 0.7, o.end = 0.3; })), Error);
  EXPECT_THROW(ClipBlend(a, a, with([](auto& o) { o.start = INFINITY; })), Error);
  EXPECT_THROW(ClipBlend(a, a, with([](auto& o) { o.start_slope = -0.1; })), Error);
  EXPECT_THROW(ClipBlend(a, a, with([](auto& o) { o.end_slope = 3.5; })), Error);
  EXPECT_THROW(ClipBlend(a, a, with([](auto& o) { o.end_slope = NAN; })), Error);
}

}  // namespace
}  // namespace shaker::test
