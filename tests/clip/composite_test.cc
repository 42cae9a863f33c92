// The clip-composite (thesis 4.3.5, 7.1.2, A.8): sequencing, layering, below-levels reads,
// holding, a mix layered over the composite, and every invalid input.
#include "clip/composite.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "clip/blend.h"
#include "clip/mix.h"
#include "clip_fixtures.h"
#include "core/error.h"
#include "fixtures/allocation_counter.h"
#include "fixtures/example_throw.h"
#include "skeleton/rigid_body.h"

namespace shaker::test {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const GroupSet kArmHead = group_bit(kGroupLeftArm) | group_bit(kGroupHeadNeck);

// Three distinguishable motions over [0, duration].
ClipPtr motion(int which, double duration = 1.0, GroupSet groups = 0) {
  return keyframed_motion(duration, 0.125, 1.7 * which, groups);
}

// The operand's pose at its own time u, over `groups`.
Pose operand_pose(const ClipPtr& c, double u, GroupSet groups) {
  Pose p = H().rest_pose();
  c->evaluate(u, groups, p);
  return p;
}

TEST(ClipComposite, EmptyDefinesNothing) {
  const CompositePtr c = make_composite(H());
  EXPECT_EQ(c->interval().start, 0.0);
  EXPECT_EQ(c->interval().end, 0.0);
  EXPECT_EQ(c->defined_groups(0.0), kNoGroups);
  EXPECT_EQ(c->segment_at(kGroupWaist, 0.0), -1);
  EXPECT_EQ(c->next_free_level(H().all_groups()), 0);
  for (int g = 0; g < H().group_count(); ++g) EXPECT_EQ(c->top_levels().level[g], 0);
  EXPECT_EQ(c->top_levels().level[H().group_count()], -1);
  Pose p;
  EXPECT_THROW(c->evaluate(0.0, group_bit(kGroupWaist), p), Error);
}

TEST(ClipComposite, SequencesSegmentsOnTheBase) {
  const ClipPtr a = motion(0), b = motion(1), d = motion(2);
  const GroupSet all = H().all_groups();
  // a at its own times [0, 1]; b's whole [0, 1] at [1, 2]; d's [0.25, 0.75] at [3, 3.5].
  const CompositePtr c = make_composite(
      H(), {{a, all}, {b, all, 0, {}, 1.0}, {d, all, 0, TimeInterval{0.25, 0.75}, 3.0}});
  EXPECT_EQ(c->interval().start, 0.0);
  EXPECT_EQ(c->interval().end, 3.5);
  EXPECT_EQ(c->segments()[1].source->start, 0.0);
  EXPECT_EQ(c->segments()[2].placement().end, 3.5);
  struct Case {
    double t;
    int segment;
    double operand_time;
  };
  for (const Case& k :
       {Case{0.5, 0, 0.5}, Case{1.0, 1, 0.0},  // abutting: the later plays
        Case{1.5, 1, 0.5}, Case{2.0, 1, 1.0}, Case{3.25, 2, 0.5}, Case{3.5, 2, 0.75}}) {
    EXPECT_EQ(c->segment_at(kGroupLeftArm, k.t), k.segment) << k.t;
    const ClipPtr& op = c->segments()[k.segment].clip;
    EXPECT_LT(pose_distance(pose_of(*c, k.t), operand_pose(op, k.operand_time, all)), 1e-12) << k.t;
  }
  EXPECT_EQ(c->defined_groups(1.7), all);
  EXPECT_TRUE(c->full_complement(0.2));
}

TEST(ClipComposite, TheBaseHoldsAcrossGapsAndBeforeItsFirstSegment) {
  const ClipPtr a = motion(0), b = motion(1);
  const GroupSet all = H().all_groups(), arm = group_bit(kGroupLeftArm), rest = all & ~arm;
  // The arm starts later than the rest; the rest has a gap [1, 2].
  const CompositePtr c = make_composite(
      H(), {{a, rest}, {b, rest, 0, {}, 2.0}, {b, arm, 0, TimeInterval{0.5, 1.0}, 1.5}});
  // In the gap: a's end for the rest; before the arm's first segment: its start.
  const Pose gap = pose_of(*c, 1.25);
  EXPECT_EQ(pose_distance(gap, operand_pose(a, 1.0, rest), rest), 0.0);
  EXPECT_EQ(pose_distance(gap, operand_pose(b, 0.5, arm), arm), 0.0);
  EXPECT_EQ(c->segment_at(kGroupLeftArm, 1.25), 2);
  // Before everything and after everything.
  EXPECT_EQ(pose_distance(pose_of(*c, -3.0), operand_pose(a, 0.0, rest), rest), 0.0);
  EXPECT_EQ(pose_distance(pose_of(*c, 9.0), operand_pose(b, 1.0, rest), rest), 0.0);
  EXPECT_EQ(pose_distance(pose_of(*c, 9.0), operand_pose(b, 1.0, arm), arm), 0.0);
  EXPECT_EQ(c->defined_groups(-3.0), all);
  // A group with no base segment is defined only while a layer on it plays.
  const GroupSet right = group_bit(kGroupRightArm);
  const CompositePtr layered_only =
      make_composite(H(), {{a, all & ~right}, {b, right, 1, TimeInterval{0.0, 0.5}, 0.25}});
  EXPECT_EQ(layered_only->defined_groups(0.1), all & ~right);
  EXPECT_EQ(layered_only->defined_groups(0.5), all);
  EXPECT_EQ(layered_only->defined_groups(0.8), all & ~right);
  EXPECT_FALSE(layered_only->full_complement(0.8));
  Pose p;
  EXPECT_THROW(layered_only->evaluate(0.8, right, p), Error);
}

TEST(ClipComposite, ALayerShadowsTheLevelsBelowOnlyOnItsGroupsWhileItPlays) {
  const ClipPtr a = motion(0, 3.0), w = motion(1, 3.0);
  const GroupSet all = H().all_groups();
  const CompositePtr c = make_composite(H(), {{a, all}, {w, kArmHead, 1, TimeInterval{1.0, 2.0}}});
  EXPECT_EQ(c->next_free_level(group_bit(kGroupLeftArm)), 2);
  EXPECT_EQ(c->next_free_level(group_bit(kGroupRightArm)), 1);
  for (double t : {1.0, 1.5, 2.0}) {
    const Pose p = pose_of(*c, t);
    EXPECT_EQ(pose_distance(p, operand_pose(w, t, kArmHead), kArmHead), 0.0) << t;
    EXPECT_EQ(pose_distance(p, operand_pose(a, t, all & ~kArmHead), all & ~kArmHead), 0.0) << t;
    EXPECT_GT(angle_between(p.rotations[kHead], operand_pose(a, t, all).rotations[kHead]), 1e-3);
  }
  for (double t : {0.5, 2.01, 2.5}) {
    EXPECT_EQ(pose_distance(pose_of(*c, t), operand_pose(a, t, all)), 0.0) << t;
    EXPECT_EQ(c->segment_at(kGroupHeadNeck, t), 0) << t;
  }
  // A layer on the root's group carries the root's curves.
  const CompositePtr root = make_composite(H(), {{a, all}, {w, group_bit(kGroupWaist), 1}});
  const GroupSet waist = group_bit(kGroupWaist);
  EXPECT_EQ(pose_distance(pose_of(*root, 1.2), operand_pose(w, 1.2, waist), waist), 0.0);
  EXPECT_GT(
      angle_between(pose_of(*root, 1.2).rotations[0], operand_pose(a, 1.2, waist).rotations[0]),
      1e-3);
}

TEST(ClipComposite, ReadsBelowTheGivenLevels) {
  const ClipPtr a = motion(0, 3.0), w = motion(1, 3.0), v = motion(2, 3.0);
  const GroupSet all = H().all_groups(), arm = group_bit(kGroupLeftArm);
  const CompositePtr c = make_composite(
      H(),
      {{a, all}, {w, kArmHead, 1, TimeInterval{1.0, 2.0}}, {v, arm, 3, TimeInterval{1.2, 1.8}}});
  EXPECT_EQ(c->top_levels().level[kGroupLeftArm], 4);
  EXPECT_EQ(c->top_levels().level[kGroupHeadNeck], 2);
  EXPECT_EQ(c->top_levels().level[kGroupRightLeg], 1);
  auto read = [&](int arm_level, int head_level) {
    BelowLevels below;
    below.level[kGroupLeftArm] = arm_level;
    below.level[kGroupHeadNeck] = head_level;
    Pose p = H().rest_pose();
    c->evaluate(1.5, kArmHead, p, &below);
    return p;
  };
  const Pose pa = operand_pose(a, 1.5, all), pw = operand_pose(w, 1.5, all),
             pv = operand_pose(v, 1.5, all);
  const GroupSet head = group_bit(kGroupHeadNeck);
  EXPECT_EQ(pose_distance(read(-1, -1), pv, arm), 0.0);  // no limit: the top
  EXPECT_EQ(pose_distance(read(9, 9), pv, arm), 0.0);    // above every level: the top
  EXPECT_EQ(pose_distance(read(3, -1), pw, arm), 0.0);   // level 2 is empty: level 1 plays
  EXPECT_EQ(pose_distance(read(2, -1), pw, arm), 0.0);
  EXPECT_EQ(pose_distance(read(1, 1), pa, kArmHead), 0.0);  // the base alone
  EXPECT_EQ(pose_distance(read(1, -1), pw, head), 0.0);     // per group
  // Below level 0 nothing is defined.
  BelowLevels none;
  none.level[kGroupLeftArm] = 0;
  EXPECT_EQ(c->defined_groups(1.5, &none), all & ~arm);
  EXPECT_EQ(c->segment_at(kGroupLeftArm, 1.5, &none), -1);
  Pose p;
  EXPECT_THROW(c->evaluate(1.5, arm, p, &none), Error);
  EXPECT_NO_THROW(c->pose(1.5, p, &none));
}

// The thesis' layered blend (7.1.2, 10.8): a mix of the rough-cut and a layered motion, added
// into the rough-cut above the levels it reads. Evaluation reaches the mix, which reads the
// rough-cut as it stood before the layer: finite, and equal to mixing the operands directly.
TEST(ClipComposite, AMixLayeredOverTheCompositeReadsItBelowItsLevel) {
  const ClipPtr a = motion(0, 3.0), w1 = motion(1, 3.0), w2 = motion(2, 3.0);
  const GroupSet all = H().all_groups(), arm = group_bit(kGroupLeftArm);
  std::vector<double> weights = uniform_weights(H(), 0.0);
  weights[kGroupLeftArm] = 0.4;
  weights[kGroupHeadNeck] = 1.0;
  const CompositePtr c1 = make_composite(H(), {{a, all}});
  MixOptions o1;
  o1.below_first = c1->top_levels();
  const ClipPtr mix1 = make_mix(c1, w1, weights, o1);
  const CompositePtr c2 =
      c1->with_segment({mix1, kArmHead, c1->next_free_level(kArmHead), TimeInterval{1.0, 2.0}});
  MixOptions o2;
  o2.below_first = c2->top_levels();
  const ClipPtr mix2 = make_mix(c2, w2, weights, o2);
  const CompositePtr c3 =
      c2->with_segment({mix2, arm, c2->next_free_level(arm), TimeInterval{1.25, 1.75}});
  EXPECT_EQ(c3->segments()[2].level, 2);
  EXPECT_EQ(c3->segments()[0].clip, c1->segments()[0].clip);  // shared, not copied
  EXPECT_EQ(c1->segments().size(), 1u);                       // the old composites stay
  EXPECT_EQ(c2->segments().size(), 2u);

  const ClipPtr direct1 = make_mix(a, w1, weights);
  const ClipPtr direct2 = make_mix(direct1, w2, weights);
  const Pose p = pose_of(*c3, 1.5);
  EXPECT_EQ(pose_distance(p, pose_of(*direct2, 1.5), arm), 0.0);
  EXPECT_EQ(pose_distance(p, pose_of(*direct1, 1.5), group_bit(kGroupHeadNeck)), 0.0);
  EXPECT_EQ(pose_distance(p, pose_of(*a, 1.5), all & ~kArmHead), 0.0);
  EXPECT_GT(angle_between(p.rotations[kLBicep], pose_of(*a, 1.5).rotations[kLBicep]), 1e-3);
  // Read below the second layer, the composite is the first mix over the base.
  BelowLevels below2;
  below2.level.fill(2);
  Pose q = H().rest_pose();
  c3->pose(1.5, q, &below2);
  EXPECT_EQ(pose_distance(q, pose_of(*direct1, 1.5), kArmHead), 0.0);
  // Adding more layers later leaves what the first mix reads unchanged.
  const CompositePtr c4 = c3->with_segment({w2, all, 3});
  EXPECT_EQ(pose_distance(pose_of(*mix1, 1.5), pose_of(*direct1, 1.5)), 0.0);
  EXPECT_EQ(pose_distance(pose_of(*c4, 1.5), pose_of(*w2, 1.5)), 0.0);
}

// A mix asks its first operand which groups it defines below the levels it reads it with.
TEST(ClipComposite, AMixSeesOnlyTheGroupsDefinedBelowItsLevels) {
  const ClipPtr a = motion(0, 3.0), w = motion(1, 3.0);
  const GroupSet all = H().all_groups(), right = group_bit(kGroupRightArm);
  const CompositePtr c = make_composite(H(), {{a, all & ~right}, {w, right, 1}});
  MixOptions o;
  o.below_first = BelowLevels();
  o.below_first->level.fill(1);
  const ClipMix mix(c, w, uniform_weights(H(), 0.0), o);
  EXPECT_EQ(mix.defined_groups(1.0), all & ~right);
  Pose p;
  EXPECT_NO_THROW(mix.pose(1.0, p));
  EXPECT_EQ(pose_distance(p, operand_pose(a, 1.0, all & ~right), all & ~right), 0.0);
}

TEST(ClipComposite, ReadsEachSegmentOnceForAllItsGroups) {
  const auto a = std::make_shared<const CountingClip>(motion(0, 3.0));
  const auto w = std::make_shared<const CountingClip>(motion(1, 3.0));
  const GroupSet all = H().all_groups();
  const CompositePtr c = make_composite(H(), {{a, all}, {w, kArmHead, 1, TimeInterval{1.0, 2.0}}});
  const int a0 = a->evaluations, w0 = w->evaluations;  // validation evaluates nothing
  Pose p;
  c->pose(0.5, p);
  EXPECT_EQ(a->evaluations - a0, 1);
  c->pose(1.5, p);
  EXPECT_EQ(a->evaluations - a0, 2);
  EXPECT_EQ(w->evaluations - w0, 1);
  // Two segments of one operand playing at different operand times: two reads.
  const CompositePtr split =
      make_composite(H(), {{a, all & ~kArmHead}, {a, kArmHead, 0, TimeInterval{0.0, 1.0}, 2.0}});
  const int a1 = a->evaluations;
  split->pose(2.5, p);
  EXPECT_EQ(a->evaluations - a1, 2);
}

TEST(ClipComposite, EvaluationAllocatesNothing) {
  const auto bases = make_example_throw_bases(H());
  const ClipPtr expr = make_example_throw(bases);
  const ClipPtr a = motion(0, 3.0), w = motion(1, 3.0);
  const GroupSet all = H().all_groups();
  const CompositePtr c1 = make_composite(H(), {{a, all}, {expr, all, 0, {}, 3.5}});
  MixOptions o;
  o.below_first = c1->top_levels();
  const CompositePtr c2 = c1->with_segment(
      {make_mix(c1, w, uniform_weights(H(), 0.5), o), kArmHead, 1, TimeInterval{1.0, 4.0}});
  Pose p;
  BelowLevels below;
  below.level.fill(1);
  const long before = allocation_count();
  for (int i = 0; i <= 1000; ++i) {
    const double t = -0.5 + 6.0 * i / 1000.0;
    c2->pose(t, p);
    c2->pose(t, p, &below);
    (void)c2->defined_groups(t, &below);
    (void)c2->segment_at(kGroupLeftArm, t);
    (void)c2->rotation(kLHand, t);
    (void)c2->translation(t);
    (void)c2->angular_velocity(kLBicep, t);
  }
  EXPECT_EQ(allocation_count() - before, 0);
  // The counter works: building allocates.
  (void)c2->with_segment({w, all, 2});
  EXPECT_GT(allocation_count() - before, 3);
}

TEST(ClipComposite, RejectsInvalidSegments) {
  const ClipPtr a = motion(0);
  const GroupSet all = H().all_groups();
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  auto rejects = [](std::vector<CompositeSegment> segments, const char* says) {
    EXPECT_THAT([&] { make_composite(H(), std::move(segments)); },
                ThrowsMessage<Error>(HasSubstr(says)))
        << says;
  };
  rejects({{a, all}, {nullptr, all}}, "segment 1 has no operand clip");
  static const CharacterModel ball = make_ball("ball", 0.1, 0.5);
  KeyframedCurves curves;
  curves.groups = ball.all_groups();
  curves.rotations.resize(1);
  curves.root = {{0.0, 1.0}, {Vec3(0.0), Vec3(1.0)}};
  rejects({{std::make_shared<const KeyframedPrimitive>(ball, curves), 1}},
          "segment 0's operand animates another character model");
  rejects({{a, kNoGroups}}, "segment 0 supplies no bodypart-groups");
  rejects({{a, group_bit(20)}}, "segment 0 names bodypart-groups humanoid lacks");
  rejects({{a, all, -1}}, "segment 0's level must lie in [0, 64), found -1");
  rejects({{a, all, kMaxCompositeLevels}}, "level must lie in [0, 64), found 64");
  for (TimeInterval bad : {TimeInterval{nan, 1.0}, TimeInterval{0.0, inf}, TimeInterval{0.5, 0.5},
                           TimeInterval{0.7, 0.2}, TimeInterval{-inf, 0.0}})
    rejects({{a, all, 0, bad}}, "source");
  rejects({{a, all, 0, TimeInterval{0.0, 0.5}, 0.5}, {a, all, 0, TimeInterval{0.5, 1.0}, nan}},
          "segment 1's placement");
  rejects({{a, all, 0, {}, inf}}, "placement");
  rejects({{a, all, 0, TimeInterval{0.0, 1e308}, 1e308}}, "placement [1e+308, inf] s");
  // Operands that do not define the segment's groups: an arm-only motion asked for everything,
  // and one that loses groups part-way through its source (a blend into an arm-only motion).
  const ClipPtr arm_only = motion(1, 2.0, group_bit(kGroupLeftArm));
  rejects({{arm_only, kArmHead}},
          "segment 0's operand does not define bodypart-group(s) Head_Neck");
  BlendOptions bo;
  bo.start = 0.6;
  bo.end = 0.8;
  const ClipPtr thinning = make_blend(a, arm_only, bo);
  EXPECT_NO_THROW(make_composite(H(), {{thinning, all, 0, TimeInterval{0.0, 0.7}}}));
  rejects({{thinning, all, 0, TimeInterval{0.0, 0.9}}}, "at t=0.9 s of its source [0, 0.9] s");
  rejects({{thinning, all, 0, TimeInterval{0.0, 1.8}}}, "at t=0.9 s of its source [0, 1.8] s");
}

TEST(ClipComposite, RejectsOverlapsOnALevelButNotAcrossLevelsOrGroups) {
  const ClipPtr a = motion(0, 2.0);
  const GroupSet all = H().all_groups(), arm = group_bit(kGroupLeftArm);
  EXPECT_THAT(
      [&] {
        make_composite(H(),
                       {{a, all, 0, TimeInterval{0.0, 1.0}}, {a, arm, 0, TimeInterval{0.5, 1.5}}});
      },
      ThrowsMessage<Error>(
          HasSubstr("segments 0 and 1 overlap on bodypart-group Left_Arm at level 0 ([0, 1] s and "
                    "[0.5, 1.5] s)")));
  // Equal starts overlap too.
  EXPECT_THROW(make_composite(H(), {{a, arm, 2}, {a, arm, 2, TimeInterval{0.0, 0.1}}}), Error);
  // Abutting, on other levels, on other groups: fine.
  EXPECT_NO_THROW(make_composite(H(), {{a, all, 0, TimeInterval{0.0, 1.0}},
                                       {a, all, 0, TimeInterval{1.0, 2.0}},
                                       {a, arm, 1, TimeInterval{0.5, 1.5}},
                                       {a, all & ~arm, 1, TimeInterval{0.5, 1.5}}}));
  // with_segment checks the new segment against the old ones, naming it by its new index.
  const CompositePtr c = make_composite(H(), {{a, all}});
  EXPECT_THAT(
      [&] {
        c->with_segment({a, arm, 0, TimeInterval{1.9, 2.0}});
      },
      ThrowsMessage<Error>(HasSubstr("segments 0 and 1 overlap")));
  EXPECT_NO_THROW(c->with_segment({a, arm, 0, TimeInterval{0.0, 1.0}, 2.0}));
  EXPECT_THROW(c->segment_at(H().group_count(), 0.0), Error);
  EXPECT_THROW(c->segment_at(-1, 0.0), Error);
}

}  // namespace
}  // namespace shaker::test
