// Transition methods and durations (motion/transition_plan.h) as pure functions of poses:
// which method is in force, how each duration method scales with distance, how the per-group
// durations resolve to one, which geometry each group gets, and every invalid input.
#include "motion/transition_plan.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "ik/pose_distance.h"
#include "skeleton/humanoid.h"

namespace shaker::motion {
namespace {

const CharacterModel& H() { return humanoid(); }

Pose rest_at(const Vec3& offset) {
  Pose p = H().rest_pose();
  p.root += offset;
  return p;
}

Pose arm_raised(double angle) {
  Pose p = H().rest_pose();
  p.rotations[kLBicep] = axis_angle({1.0, 0.0, 0.0}, -angle);
  return p;
}

struct Inputs {
  std::vector<double> limits = mass_speed_limits(H());
  DurationInputs in;
  Inputs(const Pose& start, const Pose& end, const Pose& proto, double proto_seconds = 0.8) {
    in.model = &H();
    in.groups = H().all_groups();
    in.start = start;
    in.end = end;
    in.proto_start = proto;
    in.proto_seconds = proto_seconds;
    in.limits = limits;
  }
};

TransitionMethods methods(TransitionDuration d, TransitionResolve r = TransitionResolve::kMean) {
  TransitionMethods m;
  m.duration = d;
  m.resolve = r;
  return m;
}

const GroupTiming& group(const TransitionTiming& t, const std::string& name) {
  for (const GroupTiming& g : t.groups) {
    if (g.group == name) return g;
  }
  throw Error("no group " + name);
}

TEST(TransitionPlan, TheScriptOverridesTheStyleWhichOverridesTheModel) {
  const MotionModelEntry& e = motion_model_entry("reach");
  TransitionPreferences style;
  TransitionControls script;
  TransitionMethods m = choose_methods(e, style, script);
  EXPECT_EQ(m.duration, e.transition_duration);
  EXPECT_EQ(m.geometry, e.transition_geometry);
  EXPECT_EQ(m.resolve, e.transition_resolve);
  style.duration = TransitionDuration::kConstant;
  style.geometry = TransitionGeometry::kWarpNamed;
  style.warp_groups = {"Torso"};
  style.resolve = TransitionResolve::kFastestLegal;
  m = choose_methods(e, style, script);
  EXPECT_EQ(m.duration, TransitionDuration::kConstant);
  EXPECT_EQ(m.warp_groups, std::vector<std::string>{"Torso"});
  EXPECT_EQ(m.resolve, TransitionResolve::kFastestLegal);
  script.duration = TransitionDuration::kFastAsPossible;
  script.geometry = TransitionGeometry::kBlend;
  script.resolve = TransitionResolve::kMean;
  script.seconds = 0.7;
  m = choose_methods(e, style, script);
  EXPECT_EQ(m.duration, TransitionDuration::kFastAsPossible);
  EXPECT_EQ(m.geometry, TransitionGeometry::kBlend);
  EXPECT_TRUE(m.warp_groups.empty());
  EXPECT_EQ(m.resolve, TransitionResolve::kMean);
  EXPECT_EQ(m.seconds, 0.7);
}

TEST(TransitionPlan, ProportionalDoublesWhenThePoseDistanceDoubles) {
  // Only the root group moves: 0.2 m in the prototype, 0.3 and 0.6 m in the transitions.
  const Pose end = rest_at(Vec3(0.0));
  const Pose proto = rest_at({0.0, 0.0, -0.2});
  const TransitionTiming one = transition_duration(Inputs(rest_at({0.0, 0.0, -0.3}), end, proto).in,
                                                   methods(TransitionDuration::kProportional));
  const TransitionTiming two = transition_duration(Inputs(rest_at({0.0, 0.0, -0.6}), end, proto).in,
                                                   methods(TransitionDuration::kProportional));
  EXPECT_NEAR(group(one, "Waist").seconds, 0.8 * 1.5, 1e-9);
  EXPECT_NEAR(group(two, "Waist").seconds, 2.0 * group(one, "Waist").seconds, 1e-9);
  EXPECT_NEAR(two.unrounded, 2.0 * one.unrounded, 1e-9);
  EXPECT_NEAR(two.seconds, 2.0 * one.seconds, 1.0 / 30.0);
  EXPECT_FALSE(group(one, "Left_Arm").moves);
}

TEST(TransitionPlan, ConstantIsThePrototypesDurationAndFastIsThePeakAtTheLimit) {
  const Inputs i(arm_raised(1.2), arm_raised(0.0), arm_raised(0.6));
  EXPECT_NEAR(transition_duration(i.in, methods(TransitionDuration::kConstant)).unrounded, 0.8,
              1e-12);
  const TransitionTiming fast =
      transition_duration(i.in, methods(TransitionDuration::kFastAsPossible));
  const GroupTiming& arm = group(fast, "Left_Arm");
  const double limit = i.limits[H().group_index("Left_Arm")];
  EXPECT_NEAR(arm.seconds, kHermitePeak * arm.distance / limit, 1e-12);
  EXPECT_NEAR(fast.unrounded, arm.seconds, 1e-12);  // the only group that moves
  EXPECT_NEAR(fast.seconds, std::max(2.0, std::ceil(arm.seconds * 30.0)) / 30.0, 1e-12);
}

TEST(TransitionPlan, AGroupStillInThePrototypeTakesTheNormalMovementsDuration) {
  // The prototype does not move the arm; the transition does.
  const Inputs i(arm_raised(1.0), arm_raised(0.0), arm_raised(0.0));
  const TransitionTiming t = transition_duration(i.in, methods(TransitionDuration::kProportional));
  const GroupTiming& arm = group(t, "Left_Arm");
  EXPECT_TRUE(arm.moves);
  EXPECT_LT(arm.proto_distance, 1e-12);
  const double limit = i.limits[H().group_index("Left_Arm")];
  EXPECT_NEAR(arm.seconds, kHermitePeak * arm.distance / (kNormalSpeedFraction * limit), 1e-12);
}

TEST(TransitionPlan, FastestLegalIsTheShortestLengthenedToTheLimits) {
  // The arm moves far (slow under proportional), the root a little.
  Pose start = arm_raised(1.4);
  start.root.z -= 0.05;
  const Pose proto = rest_at({0.0, 0.0, -0.3});
  const Inputs i(start, H().rest_pose(), proto);
  const TransitionTiming mean = transition_duration(
      i.in, methods(TransitionDuration::kProportional, TransitionResolve::kMean));
  const TransitionTiming legal = transition_duration(
      i.in, methods(TransitionDuration::kProportional, TransitionResolve::kFastestLegal));
  const double shortest = std::min(group(mean, "Waist").seconds, group(mean, "Left_Arm").seconds);
  EXPECT_NEAR(legal.unrounded, std::max(shortest, fastest_legal_seconds(mean.groups, i.in)), 1e-12);
  EXPECT_LT(legal.unrounded, mean.unrounded);
  EXPECT_NEAR(mean.unrounded,
              0.5 * (group(mean, "Waist").seconds + group(mean, "Left_Arm").seconds), 1e-12);
}

TEST(TransitionPlan, AnExplicitDurationAndTheShortestTransition) {
  const Inputs i(arm_raised(1.0), arm_raised(0.0), arm_raised(0.5));
  TransitionMethods m = methods(TransitionDuration::kProportional);
  m.seconds = 1.234;
  EXPECT_NEAR(transition_duration(i.in, m).unrounded, 1.234, 1e-12);
  EXPECT_NEAR(transition_duration(i.in, m).seconds, 38.0 / 30.0, 1e-12);
  const Inputs same(H().rest_pose(), H().rest_pose(), arm_raised(0.5));
  EXPECT_NEAR(transition_duration(same.in, methods(TransitionDuration::kProportional)).seconds,
              10.0 / 30.0, 1e-12);  // kMinPacedTransition
  EXPECT_NEAR(transition_duration(same.in, methods(TransitionDuration::kFastAsPossible)).seconds,
              kMinTransitionFrames / 30.0, 1e-12);
}

TEST(TransitionPlan, ShapesPerGroupWithTheLegsAlwaysWarped) {
  const int arm = H().group_index("Left_Arm"), torso = H().group_index("Torso");
  const int legs[] = {H().group_index("Left_Leg"), H().group_index("Right_Leg")};
  TransitionMethods m;
  m.geometry = TransitionGeometry::kBest;
  // The arm starts 1.2 rad from the prototype's start: pose-to-pose; everything else: warp.
  std::array<TransitionShape, kMaxGroups> s =
      transition_shapes(H(), m, arm_raised(1.2), H().rest_pose());
  EXPECT_EQ(s[arm], TransitionShape::kPoseToPose);
  EXPECT_EQ(s[torso], TransitionShape::kWarp);
  s = transition_shapes(H(), m, arm_raised(0.05), H().rest_pose());
  EXPECT_EQ(s[arm], TransitionShape::kWarp);
  for (TransitionGeometry g : {TransitionGeometry::kBlend, TransitionGeometry::kPoseToPose}) {
    m.geometry = g;
    s = transition_shapes(H(), m, arm_raised(1.2), H().rest_pose());
    EXPECT_EQ(s[arm], g == TransitionGeometry::kBlend ? TransitionShape::kBlend
                                                      : TransitionShape::kPoseToPose);
    for (int leg : legs) EXPECT_EQ(s[leg], TransitionShape::kWarp);
  }
  m.geometry = TransitionGeometry::kWarpNamed;
  m.warp_groups = {"Left_Arm"};
  s = transition_shapes(H(), m, arm_raised(1.2), H().rest_pose());
  EXPECT_EQ(s[arm], TransitionShape::kWarp);
  EXPECT_EQ(s[torso], TransitionShape::kPoseToPose);
  m.warp_groups = {"Left_Am"};
  try {
    transition_shapes(H(), m, arm_raised(1.2), H().rest_pose());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "warp-named: no bodypart-group 'Left_Am', did you mean 'Left_Arm'?");
  }
}

TEST(TransitionPlan, RejectsInvalidInput) {
  const TransitionMethods m;
  Inputs i(arm_raised(1.0), arm_raised(0.0), arm_raised(0.5));
  DurationInputs bad = i.in;
  bad.model = nullptr;
  EXPECT_THROW(transition_duration(bad, m), Error);
  bad = i.in;
  bad.fps = 0.0;
  EXPECT_THROW(transition_duration(bad, m), Error);
  bad = i.in;
  bad.proto_seconds = 0.0;
  EXPECT_THROW(transition_duration(bad, m), Error);
  bad = i.in;
  bad.proto_seconds = NAN;
  EXPECT_THROW(transition_duration(bad, m), Error);
  bad = i.in;
  bad.limits = std::span<const double>(i.limits).first(3);
  EXPECT_THROW(transition_duration(bad, m), Error);
}

}  // namespace
}  // namespace shaker::motion
