// Upward resumptions (thesis 6.2.3.3): an action beneath a layer interrupted while the layer
// plays on, and the script's references to later actions kept through the interrupt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "director_fixture.h"
#include "script/resynthesis.h"
#include "script/script_edits.h"

namespace shaker::script::test {
namespace {

constexpr double kFps = 30.0;
constexpr const char* kWatch =
    "check-watch start=goal:1.2 groups=Left_Arm,Head_Neck,Torso:blend:0.5";

Script walk_then_peer_with_watch_on_the_peer() {
  Script s = script_of({"walk path=0,4", "peer target=1,1.6,3"});
  ActionWords w = action_words("check-watch start=0.3 groups=Left_Arm");
  w.layered = true;
  add_layer(s, w);  // on the peer, action 2
  s.holds.push_back({1, group_bit(humanoid().group_index("Right_Arm")), "", std::nullopt});
  Tweak t;
  t.kind = TweakKind::kKey;
  t.action = 1;
  t.at = 1.0;
  t.target = "R_Forearm";
  t.rotate = Vec3(0.0, 10.0, 0.0);
  s.tweaks.push_back(t);
  return s;
}

TEST(UpwardResumption, AnInterruptKeepsTheLayersHoldsAndTweaksOnTheActionsTheyNamed) {
  Script s = walk_then_peer_with_watch_on_the_peer();
  const Directed d = direct_script(s);
  const double t = std::round(1.0 * kFps) / kFps;
  const Script e = interrupt_action(s, d.state.performance, t, action(s, "motionless"), kFps);
  ASSERT_EQ(e.actions.size(), 3u);
  EXPECT_EQ(e.actions[1].action.motion_model, "motionless");
  // The peer is action 3 now, and what was attached to it follows it there.
  EXPECT_EQ(e.layers.at(0).spec.under, 2);
  EXPECT_EQ(e.holds.at(0).action, 2);
  EXPECT_EQ(e.tweaks.at(0).action, 2);
  const Directed after = direct_script(e);
  const PerformedAction& peer = after.state.performance.actions.at(2);
  EXPECT_EQ(peer.entry->name, "peer");
  // The check-watch begins 0.3 s into the peer, as it did before the interrupt.
  EXPECT_NEAR(after.state.performance.layered.at(0).start.time, peer.start.time + 0.3, 0.5 / kFps);
}

// The pop ratio over 0.2 s either side of `t`.
double pop_at(const Directed& d, double t) {
  const quality::ActorMeasureInputs part =
      quality::slice_measure_inputs(d.inputs, {t - 0.2, t + 0.2});
  return quality::measure_motion(part.motion, part.plants, part.goals).pop_ratio;
}

const quality::GoalResult* goal_named(const Directed& d, const std::string& name) {
  for (const quality::GoalResult& g : d.metrics.goals)
    if (g.name == name) return &g;
  return nullptr;
}

// A walk, then a peer; a check-watch layered on the walk that is still holding the head when
// the walk ends.
Script watch_outlasting_the_walk(bool layered) {
  Script s = script_of({"walk path=0,2"});
  if (layered) {
    ActionWords w =
        action_words("check-watch start=goal:1.2 groups=Left_Arm,Head_Neck,Torso:blend:0.5");
    w.layered = true;
    add_layer(s, w);
  }
  add_action(s, action_words("peer target=1.5,1.6,3"));
  return s;
}

TEST(UpwardResumption, ALayerOutlastingTheActionBeneathHandsTheNextOneItsGoalsGroups) {
  const Directed base = direct_script(watch_outlasting_the_walk(false));
  const Directed d = direct_script(watch_outlasting_the_walk(true));
  ASSERT_EQ(d.state.layers.size(), 1u);
  const PlacedLayer& l = d.state.layers[0];
  const PerformedAction& peer = d.state.performance.actions.at(1);
  // The walk ends under the check-watch: the layer now lies on the peer, and gives it the head
  // its gaze needs over the peer's own transition in, keeping the arm and torso.
  ASSERT_LT(peer.window.start, l.body.end);
  EXPECT_EQ(l.under, 1);
  ASSERT_EQ(l.handbacks.size(), 1u);
  const LayerHandback& back = l.handbacks[0];
  EXPECT_EQ(back.action, 1);
  EXPECT_EQ(back.groups, group_bit(humanoid().group_index("Head_Neck")));
  ASSERT_TRUE(d.state.transitions.at(1));
  EXPECT_EQ(back.resumption.start, d.state.transitions[1]->interval.start);
  EXPECT_EQ(back.resumption.end, d.state.transitions[1]->interval.end);
  // The peer's gaze is met (it was not measured, the head the layer's until 3.1 s), and so is
  // the check-watch's.
  const quality::GoalResult* gaze = goal_named(d, "2.gaze");
  ASSERT_TRUE(gaze);
  EXPECT_TRUE(gaze->met) << gaze->error;
  EXPECT_LT(gaze->error, 0.01);  // degrees
  const quality::GoalResult* watch = goal_named(d, "3.gaze");
  ASSERT_TRUE(watch);
  EXPECT_TRUE(watch->met) << watch->error;
  // After the handback the head is the peer's bit for bit, while the arm is still the layer's.
  const Clip& rough = *d.state.performance.rough_cut;
  const int head = humanoid().group_index("Head_Neck"), arm = humanoid().group_index("Left_Arm");
  for (double t = back.resumption.end + 1.0 / kFps; t < l.body.end; t += 0.1) {
    const Pose got = pose_at(rough, t), beneath = pose_at(*base.state.performance.rough_cut, t);
    bool arm_differs = false;
    for (int b = 0; b < humanoid().bodypart_count(); ++b) {
      const int g = humanoid().bodypart(b).group;
      if (g == head) {
        EXPECT_EQ(got.rotations[size_t(b)], beneath.rotations[size_t(b)]) << t;
      }
      if (g == arm)
        arm_differs = arm_differs || got.rotations[size_t(b)] != beneath.rotations[size_t(b)];
    }
    EXPECT_TRUE(arm_differs) << t;
  }
  // No pop of its own at any boundary (the walk's turn into the peer pops its heel by 3.03 at
  // 1.87 s with or without the layer), no skate.
  for (double at : {l.transition_in.start, l.body.start, back.resumption.start, back.resumption.end,
                    l.resumption.start, l.resumption.end})
    EXPECT_LT(pop_at(d, at), std::max(2.0, 1.01 * pop_at(base, at))) << at << " s";
  EXPECT_LT(d.metrics.skate_mm, 1.0);
  // The same bytes twice.
  const Directed again = direct_script(watch_outlasting_the_walk(true));
  ASSERT_EQ(again.inputs.motion.poses.size(), d.inputs.motion.poses.size());
  for (size_t f = 0; f < d.inputs.motion.poses.size(); ++f) {
    ASSERT_EQ(again.inputs.motion.poses[f].root, d.inputs.motion.poses[f].root) << f;
    ASSERT_EQ(again.inputs.motion.poses[f].rotations, d.inputs.motion.poses[f].rotations) << f;
  }
}

// A trigger interrupts the walk under the check-watch with a peer (script_edits.h): the layer
// plays on, over the peer now, and gives it the head; the frames before t are as they were.
TEST(UpwardResumption, AnInterruptedActionBeneathALayerHandsItsSuccessorTheGroupsItNeeds) {
  Script s = script_of({"walk path=0,4"});
  ActionWords w = action_words(kWatch);
  w.layered = true;
  add_layer(s, w);
  const Directed before = direct_script(s);
  const double t = std::round(1.4 * kFps) / kFps;  // the check-watch holds the watch up
  ASSERT_LT(before.state.layers.at(0).body.start, t);
  const Script e =
      interrupt_action(s, before.state.performance, t, action(s, "peer target=1.5,1.6,2"), kFps);
  Directed after{e, before.state, {}, {}};
  const motion::EmptyWorld world;
  resynthesize(after.script, t, library(), world, after.state);
  after.inputs = quality::actor_measure_inputs(after.script.actor, after.state.performance,
                                               *after.state.final_cut);
  after.metrics =
      quality::measure_motion(after.inputs.motion, after.inputs.plants, after.inputs.goals);
  const PlacedLayer& l = after.state.layers.at(0);
  EXPECT_EQ(l.under, 1);
  ASSERT_EQ(l.handbacks.size(), 1u);
  EXPECT_EQ(l.handbacks[0].resumption.start, t);
  EXPECT_EQ(l.handbacks[0].groups, group_bit(humanoid().group_index("Head_Neck")));
  // Before t, byte for byte.
  const int frames = int(std::lround(t * kFps));
  const SampledFrames &x = before.state.final_cut->clip->frames(),
                      &y = after.state.final_cut->clip->frames();
  ASSERT_GE(y.frame_count, frames);
  for (int f = 0; f < frames; ++f) ASSERT_EQ(x.root[size_t(f)], y.root[size_t(f)]) << f;
  const quality::GoalResult* gaze = goal_named(after, "2.gaze");
  ASSERT_TRUE(gaze);
  EXPECT_TRUE(gaze->met) << gaze->error;
  for (double at : {t, l.handbacks[0].resumption.end, l.resumption.start, l.resumption.end})
    EXPECT_LT(pop_at(after, at), 2.0) << at << " s";
  EXPECT_LT(after.metrics.skate_mm, 1.0);
}

// A layer's later action started by its own method reads the action beneath as its predecessor
// lets go: the check-watch moved onto the peer when the walk ended, so the second one's
// `canonical:away` is the peer's (the walk has no such key-time).
TEST(UpwardResumption, ALaterStreamActionsStartReadsTheActionNowBeneath) {
  Script s = script_of({"walk path=0,2"});
  ActionWords first = action_words("check-watch start=0.1 groups=Left_Arm");
  first.layered = true;
  add_layer(s, first);
  ActionWords second = action_words("check-watch start=canonical:away");
  second.layered = true;
  second.layer_then = true;
  add_layer(s, second);
  add_action(s, action_words("peer target=0,1.6,5 hold-duration=2"));
  const Directed d = direct_script(s);
  ASSERT_EQ(d.state.layers.size(), 2u);
  const PerformedAction& peer = d.state.performance.actions.at(1);
  EXPECT_EQ(d.state.layers[0].under, 1);
  EXPECT_EQ(d.state.layers[1].anchor, std::round(peer.clock().seconds(2.0) * kFps) / kFps);
  EXPECT_EQ(d.state.performance.layered.at(1).start.time, d.state.layers[1].anchor);
  for (double at : {d.state.layers[1].transition_in.start, d.state.layers[1].resumption.end})
    EXPECT_LT(pop_at(d, at), 2.0) << at << " s";
  EXPECT_LT(d.metrics.skate_mm, 1.0);
}

}  // namespace
}  // namespace shaker::script::test
