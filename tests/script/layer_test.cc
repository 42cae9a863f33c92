// Layering (thesis 6.2) end to end: each combination method on a known pair, the start methods
// (offset, canonical, absolute, goal positioning, closest approach), resumptions measured at
// their boundaries, the invariants the layer and the motion beneath it hold, and every invalid
// layer input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>

#include "core/error.h"
#include "director_fixture.h"
#include "script/layer_placement.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::script::test {
namespace {

Script layered(const std::vector<std::string>& base, const std::string& layer) {
  Script s = script_of(base);
  ActionWords w = action_words(layer);
  w.layered = true;
  add_layer(s, w);
  return s;
}

bool same_pose(const Pose& a, const Pose& b) {
  return a.root == b.root &&
         std::memcmp(a.rotations.data(), b.rotations.data(), sizeof(a.rotations)) == 0;
}

Vec3 point_at(const Clip& c, const std::string& handle, double t) {
  const Handle& h = humanoid().handle(handle);
  return world_point(humanoid(), pose_at(c, t), h.bodypart, h.point);
}

constexpr const char* kWalk = "walk path=0,4";

TEST(Layer, ReplaceReproducesTheLayeredMotionOnItsGroupsAndTheUnderlyingElsewhere) {
  const Directed base = direct_script(script_of({kWalk}));
  const Directed d = direct_script(layered({kWalk}, "check-watch start=0.5 groups=Left_Arm"));
  ASSERT_EQ(d.state.layers.size(), 1u);
  const PlacedLayer& l = d.state.layers[0];
  EXPECT_EQ(l.level, 1);
  const Clip& rough = *d.state.performance.rough_cut;
  const int arm = humanoid().group_index("Left_Arm");
  ASSERT_GT(l.body.duration(), 0.2);
  for (double t : {l.body.start, 0.5 * (l.body.start + l.body.end), l.body.end - 1.0 / 30}) {
    // The left arm is check-watch's own, every other group the walk's, bit for bit.
    const Pose got = pose_at(rough, t), walk = pose_at(*base.state.performance.rough_cut, t);
    const Pose watch = pose_at(*l.motion, t);
    for (int b = 0; b < humanoid().bodypart_count(); ++b) {
      const bool in_arm = humanoid().bodypart(b).group == arm;
      EXPECT_EQ(got.rotations[size_t(b)],
                in_arm ? watch.rotations[size_t(b)] : walk.rotations[size_t(b)])
          << humanoid().bodypart(b).name << " at " << t;
    }
    EXPECT_EQ(got.root, walk.root);
  }
}

constexpr const char* kWatch =
    "check-watch start=goal:1.5 groups=Left_Arm,Head_Neck,Torso:blend:0.5";
constexpr const char* kTable = "0.5,1,2";  // a newspaper on a counter

// The layered action's achieve-goal, in animation seconds.
double goal_seconds(const Directed& d) {
  const PerformedAction& a = d.state.performance.layered.at(0);
  return a.clock().seconds(
      entry_canonical(a, a.style->style().transition.enter, a.entry->achieve_goal));
}

TEST(Layer, DifferentialAtWeightZeroReproducesTheUnderlyingMotionBitForBit) {
  const Directed base = direct_script(script_of({kWalk}));
  const Directed d = direct_script(layered(
      {kWalk}, "check-watch start=0.5 groups=Left_Arm:differential:0,Waist:differential:0"));
  ASSERT_EQ(d.state.layers.size(), 1u);
  EXPECT_EQ(d.state.layers[0].groups, kNoGroups);
  const std::vector<Pose>& a = base.inputs.motion.poses;
  const std::vector<Pose>& b = d.inputs.motion.poses;
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) ASSERT_TRUE(same_pose(a[f], b[f])) << "frame " << f;
}

TEST(Layer, ADifferentialLayerAddsItsChangeOntoTheUnderlyingMotion) {
  const Directed base = direct_script(script_of({kWalk}));
  const Directed d =
      direct_script(layered({kWalk}, "check-watch start=0.5 groups=Left_Arm:differential:1"));
  const PlacedLayer& l = d.state.layers.at(0);
  const double t = 0.5 * (l.body.start + l.body.end);
  // The forearm's rotation: the walk's with the check-watch's change since its start on top.
  const int b = humanoid().find_bodypart("L_Forearm");
  const Quat change = pose_at(*l.motion, t).rotations[size_t(b)] *
                      glm::inverse(pose_at(*l.motion, l.transition_in.start).rotations[size_t(b)]);
  const Quat want = change * pose_at(*base.state.performance.rough_cut, t).rotations[size_t(b)];
  const Quat got = pose_at(*d.state.performance.rough_cut, t).rotations[size_t(b)];
  EXPECT_NEAR(std::abs(glm::dot(want, got)), 1.0, 1e-12);
  EXPECT_GT(glm::degrees(2.0 * std::acos(std::min(1.0, std::abs(change.w)))), 20.0);
}

TEST(Layer, ABlendedLayersGoalIsMetWithinItsTolerance) {
  const Directed d = direct_script(layered({kWalk}, kWatch));
  bool found = false;
  for (const quality::GoalResult& g : d.metrics.goals) {
    if (g.name != "2.gaze") continue;
    found = true;
    EXPECT_TRUE(g.met) << g.error << " deg, tolerance " << g.tolerance;
    EXPECT_LT(g.error, 2.0);
  }
  EXPECT_TRUE(found);
  EXPECT_LT(d.metrics.skate_mm, 1.0);
}

TEST(Layer, GoalPositioningPutsTheGoalWhereAskedWithinOneFrame) {
  for (const double at : {1.2, 1.5, 2.0}) {
    const Directed d = direct_script(layered(
        {kWalk}, "check-watch start=goal:" + format_number(at) + " groups=Left_Arm,Head_Neck"));
    EXPECT_NEAR(goal_seconds(d), at, 1.0 / 30 + 1e-9) << at;
    EXPECT_DOUBLE_EQ(d.state.layers[0].anchor, at);
    EXPECT_LT(d.state.layers[0].transition_in.start, at);
  }
  // On a key-time of the underlying action: the reach's touch at the jump's mid-flight.
  const Directed j = direct_script(
      layered({"jump"},
              "reach target=0.3,2.1,0.3 hold-duration=0 groups=Left_Arm start=goal:canonical:2.5"));
  const PerformedAction& jump = j.state.performance.actions[0];
  EXPECT_NEAR(goal_seconds(j), jump.clock().seconds(2.5), 1.0 / 30 + 1e-9);
}

TEST(Layer, TheOptimisedStartFindsTheWalksClosestApproachToATableWithinOneFrame) {
  const Directed base = direct_script(script_of({kWalk}));
  const Vec3 table(0.5, 1.0, 2.0);
  // Brute force at 300 fps over the walk.
  const PerformedAction& walk = base.state.performance.actions[0];
  double best = HUGE_VAL, when = 0.0;
  for (double t = walk.window.start; t <= walk.window.end; t += 1.0 / 300) {
    const double dist =
        glm::length(point_at(*base.state.performance.rough_cut, "Head.eyes", t) - table);
    if (dist < best) best = dist, when = t;
  }
  EXPECT_GT(when, 1.0);
  const Directed d = direct_script(layered(
      {kWalk},
      std::string("reach target=") + kTable +
          " hold-duration=0 look=false groups=Left_Arm start=goal:closest:Head.eyes:" + kTable));
  EXPECT_NEAR(d.state.layers[0].anchor, when, 1.0 / 30);
  EXPECT_NEAR(goal_seconds(d), when, 2.0 / 30);
  // Its goal met there, and the feet still planted.
  EXPECT_LT(*d.metrics.goal_error_mm, 10.0);
  EXPECT_LT(d.metrics.skate_mm, 1.0);
}

TEST(Layer, TheLeastVelocityStartFindsWhenTheHandMovesSlowestWithinOneFrame) {
  const Directed base = direct_script(script_of({kWalk}));
  const PerformedAction& walk = base.state.performance.actions[0];
  const Clip& rough = *base.state.performance.rough_cut;
  double best = HUGE_VAL, when = 0.0;
  for (double t = walk.window.start; t <= walk.window.end; t += 1.0 / 300) {
    const double step = glm::length(point_at(rough, "L_Hand.palm", t + 0.5 / 30) -
                                    point_at(rough, "L_Hand.palm", t - 0.5 / 30));
    if (step < best) best = step, when = t;
  }
  const Directed d = direct_script(
      layered({kWalk}, "check-watch groups=Left_Arm start=least-velocity:L_Hand.palm"));
  EXPECT_NEAR(d.state.layers[0].anchor, when, 1.0 / 30);
  EXPECT_DOUBLE_EQ(d.state.layers[0].transition_in.start, d.state.layers[0].anchor);
  // Slower there than on average over the walk.
  EXPECT_LT(best, 0.5 *
                      glm::length(point_at(rough, "L_Hand.palm", walk.window.end) -
                                  point_at(rough, "L_Hand.palm", walk.window.start)) /
                      (walk.window.duration() * 30));
}

TEST(Layer, OffsetCanonicalAndAbsoluteStartsPlaceTheLayersStart) {
  const Directed base = direct_script(script_of({kWalk}));
  const PerformedAction& walk = base.state.performance.actions[0];
  const struct {
    const char* start;
    double want;
  } rows[] = {
      {"0.5", 0.5},
      {"offset:0.8", 0.8},
      {"at:1.1", 1.1},
      {"canonical:2", std::round(walk.clock().seconds(2.0) * 30) / 30},
  };
  for (const auto& r : rows) {
    const Directed d = direct_script(
        layered({kWalk}, std::string("check-watch groups=Left_Arm start=") + r.start));
    EXPECT_DOUBLE_EQ(d.state.layers[0].transition_in.start, r.want) << r.start;
    EXPECT_DOUBLE_EQ(d.state.performance.layered[0].start.time, r.want) << r.start;
  }
}

TEST(Layer, ResumptionsAddNoPopAndNoFootSkate) {
  const Directed base = direct_script(script_of({kWalk}));
  const Directed d = direct_script(layered({kWalk}, kWatch));
  const PlacedLayer& l = d.state.layers.at(0);
  EXPECT_GT(l.resumption.duration(), 0.1);
  for (double at : {l.transition_in.start, l.body.start, l.resumption.start, l.resumption.end}) {
    const TimeInterval span{at - 0.2, at + 0.2};
    const quality::ActorMeasureInputs part = quality::slice_measure_inputs(d.inputs, span);
    const quality::ActorMeasureInputs under = quality::slice_measure_inputs(base.inputs, span);
    const quality::Metrics m = quality::measure_motion(part.motion, part.plants, part.goals);
    const quality::Metrics w = quality::measure_motion(under.motion, under.plants, under.goals);
    // Under 2, or within 1% of the walk alone there (its own arm swing pops at 1.63 s, its
    // right hand by 2.5 at 0.4 s).
    EXPECT_LT(m.pop_ratio, std::max(2.0, 1.01 * w.pop_ratio)) << at << " s, " << m.pop.handle;
    EXPECT_LT(m.skate_mm, 1.0) << at;
  }
  // The layer's groups are the walk's again after the resumption, and the legs always were.
  const double after = l.resumption.end + 0.1;
  EXPECT_TRUE(same_pose(pose_at(*d.state.performance.rough_cut, after),
                        pose_at(*base.state.performance.rough_cut, after)));
}

TEST(Layer, TheLayersInvariantsHoldOnItsGroupsOnly) {
  const Directed d = direct_script(layered({kWalk}, "check-watch start=0.5 groups=Left_Arm"));
  const PerformedAction& watch = d.state.performance.layered.at(0);
  for (const motion::ActionInvariant& inv : watch.output.invariants) {
    const int g = humanoid().bodypart(inv.handle.bodypart).group;
    if (g != humanoid().group_index("Left_Arm")) {
      EXPECT_FALSE(active_seconds(watch, inv)) << inv.name;
    }
  }
  for (const ik::TimedConstraint& c : action_constraints(humanoid(), watch))
    EXPECT_EQ(c.groups & ~group_bit(humanoid().group_index("Left_Arm")), kNoGroups);
}

TEST(Layer, TheSameScriptTwiceGivesTheSameBytes) {
  const Directed a = direct_script(layered({kWalk}, kWatch));
  const Directed b = direct_script(layered({kWalk}, kWatch));
  const std::vector<Pose>& pa = a.inputs.motion.poses;
  const std::vector<Pose>& pb = b.inputs.motion.poses;
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t f = 0; f < pa.size(); ++f) ASSERT_TRUE(same_pose(pa[f], pb[f])) << f;
}

TEST(Layer, EveryInvalidLayerInputIsAClearError) {
  const CharacterModel& m = humanoid();
  expect_error([&] { parse_layer_groups("Left_Arn", m); }, "did you mean 'Left_Arm'");
  expect_error([&] { parse_layer_groups("Left_Arm,Left_Arm", m); }, "named twice");
  expect_error([&] { parse_layer_groups("Left_Arm:mix", m); }, "replace|blend|differential");
  expect_error([&] { parse_layer_groups("Left_Arm:blend:1.5", m); }, "weight in 0..1");
  expect_error([&] { parse_layer_groups("Left_Arm:replace:0.5", m); }, "weight in 0..1");
  expect_error([&] { parse_layer_groups("", m); }, "unknown bodypart-group");
  expect_error([&] { parse_layer_start("sooner", m); }, "expected a number");
  expect_error([&] { parse_layer_start("gaol:1.5", m); }, "unknown start method 'gaol'");
  expect_error([&] { parse_layer_start("goal:", m); }, "expected a number");
  expect_error([&] { parse_layer_start("at:1e9", m); }, "-600..600");
  expect_error([&] { parse_layer_start("canonical:-1", m); }, "at least 0");
  expect_error([&] { parse_layer_start("closest:R_Hand.plam:0,1,1", m); }, "R_Hand.palm");
  expect_error([&] { parse_layer_start("closest:R_Hand.palm", m); }, "closest:HANDLE:X,Y,Z");
  expect_error([&] { parse_layer_start("closest:R_Hand.palm:0,1", m); }, "the target");
  expect_error([&] { parse_layer_start("least-velocity:nose", m); }, "unknown handle");
  // In a script: layered on nothing, a key-time the action lacks, a goal before the animation.
  Script empty;
  empty.actor = {"a", &humanoid(), {}, std::nullopt};
  ActionWords w = action_words("check-watch");
  w.layered = true;
  expect_error([&] { add_layer(empty, w); }, "layered ('and') on nothing");
  expect_error([&] { layered({kWalk}, "check-watch start-position=1,0,0"); }, "cannot set");
  expect_error([&] { layered({kWalk}, "check-watch strat=1"); }, "has no parameter 'strat'");
  expect_error([&] { direct_script(layered({"jump"}, "check-watch start=canonical:apx")); },
               "layer 1 ('check-watch'): start: jump has no key-time 'apx'");
  expect_error([&] { direct_script(layered({"jump"}, "check-watch start=canonical:9")); },
               "past jump's last");
  expect_error([&] { direct_script(layered({kWalk}, "check-watch start=goal:0.2")); },
               "before the animation does");
  Script s = layered({kWalk}, "check-watch");
  s.layers[0].spec.under = 3;
  expect_error([&] { direct_script(s); }, "layered on action 4, which the script lacks");
}

}  // namespace
}  // namespace shaker::script::test
