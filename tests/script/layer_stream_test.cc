// A layer's stream of several actions (thesis 6.2): a later action segued from the one before it
// on the layer's level, or started by its own method with a resumption to the motion beneath
// between them; the goals met, no pop at any boundary, no foot skate, the same bytes twice.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include "core/error.h"
#include "director_fixture.h"

namespace shaker::script::test {
namespace {

constexpr const char* kWalk = "walk path=0,4";

// The walk with `first` layered on it and `then` as its layer's later actions.
Script stream(const std::string& first, const std::vector<std::string>& then) {
  Script s = script_of({kWalk});
  ActionWords w = action_words(first);
  w.layered = true;
  add_layer(s, w);
  for (const std::string& words : then) {
    ActionWords t = action_words(words);
    t.layered = true;
    t.layer_then = true;
    add_layer(s, t);
  }
  return s;
}

double pop_at(const Directed& d, double t) {
  const quality::ActorMeasureInputs part =
      quality::slice_measure_inputs(d.inputs, {t - 0.2, t + 0.2});
  return quality::measure_motion(part.motion, part.plants, part.goals).pop_ratio;
}

bool same_pose(const Pose& a, const Pose& b) {
  return a.root == b.root &&
         std::memcmp(a.rotations.data(), b.rotations.data(), sizeof(a.rotations)) == 0;
}

// The goal results named `name` ("3.palm": layered actions numbered after level 0's).
const quality::GoalResult* goal(const Directed& d, const std::string& name) {
  for (const quality::GoalResult& g : d.metrics.goals)
    if (g.name == name) return &g;
  return nullptr;
}

// Every boundary of every layered action: under 2, or within 1% of the walk alone there (its
// own arm swing pops above 2 in places).
void expect_no_pop(const Directed& d, const Directed& walk) {
  for (const PlacedLayer& l : d.state.layers) {
    for (double t : {l.transition_in.start, l.transition_in.end, l.body.end, l.resumption.end})
      EXPECT_LT(pop_at(d, t), std::max(2.0, 1.01 * pop_at(walk, t))) << t << " s";
  }
  EXPECT_LT(d.metrics.skate_mm, 1.0);
}

constexpr const char* kWatch = "check-watch start=0.3 groups=Left_Arm";
constexpr const char* kReach = "reach target=0.45,1.1,2.6 hold-duration=0.3 look=false";

TEST(LayerStream, ALaterActionSeguesFromTheOneBeforeItOnTheSameLevel) {
  const Directed walk = direct_script(script_of({kWalk}));
  const Directed d = direct_script(stream(kWatch, {kReach}));
  ASSERT_EQ(d.state.layers.size(), 2u);
  ASSERT_EQ(d.state.performance.layered.size(), 2u);
  const PlacedLayer &watch = d.state.layers[0], &reach = d.state.layers[1];
  EXPECT_EQ(watch.level, 1);
  EXPECT_EQ(reach.level, 1);
  // The reach takes the arm where the check-watch lets go of it (2.6 s): no resumption between.
  EXPECT_DOUBLE_EQ(reach.transition_in.start, watch.body.end);
  EXPECT_NEAR(watch.body.end, 2.6, 1e-9);
  EXPECT_EQ(watch.resumption.duration(), 0.0);
  EXPECT_GT(reach.transition_in.duration(), 0.5);
  EXPECT_GT(reach.resumption.duration(), 0.1);
  EXPECT_TRUE(d.state.performance.layered[0].handover_keys.empty());
  EXPECT_EQ(d.state.performance.layered[1].handover_keys,
            std::vector<double>{reach.resumption.end});
  // Over the reach's body the left arm is the reach's own, every other group the walk's.
  const int arm = humanoid().group_index("Left_Arm");
  for (double t : {reach.body.start, reach.body.end - 1.0 / 30}) {
    const Pose got = pose_at(*d.state.performance.rough_cut, t);
    const Pose own = pose_at(*reach.motion, t),
               under = pose_at(*walk.state.performance.rough_cut, t);
    for (int b = 0; b < humanoid().bodypart_count(); ++b) {
      const bool in_arm = humanoid().bodypart(b).group == arm;
      EXPECT_EQ(got.rotations[size_t(b)],
                in_arm ? own.rotations[size_t(b)] : under.rotations[size_t(b)])
          << humanoid().bodypart(b).name << " at " << t;
    }
  }
  const quality::GoalResult* palm = goal(d, "3.palm");
  ASSERT_NE(palm, nullptr);
  EXPECT_TRUE(palm->met);
  EXPECT_LT(palm->error, 1.0);  // mm
  expect_no_pop(d, walk);
  const Directed again = direct_script(stream(kWatch, {kReach}));
  ASSERT_EQ(d.inputs.motion.poses.size(), again.inputs.motion.poses.size());
  for (size_t f = 0; f < d.inputs.motion.poses.size(); ++f)
    ASSERT_TRUE(same_pose(d.inputs.motion.poses[f], again.inputs.motion.poses[f])) << f;
}

constexpr const char* kTouch =
    "reach target=0.45,1.1,1.2 hold-duration=0 look=false groups=Left_Arm start=0.3";

TEST(LayerStream, ALaterStartLeavesRoomForAResumptionBetweenThem) {
  const Directed walk = direct_script(script_of({kWalk}));
  const Directed d = direct_script(stream(kTouch, {"check-watch start=at:2.2"}));
  ASSERT_EQ(d.state.layers.size(), 2u);
  const PlacedLayer &touch = d.state.layers[0], &watch = d.state.layers[1];
  EXPECT_EQ(watch.level, touch.level);
  EXPECT_GT(touch.resumption.duration(), 0.1);
  EXPECT_LT(touch.resumption.end, 2.2);
  EXPECT_DOUBLE_EQ(watch.transition_in.start, 2.2);
  EXPECT_EQ(d.state.performance.layered[0].handover_keys,
            std::vector<double>{touch.resumption.end});
  // Between them the arm is the walk's again, bit for bit.
  for (double t = touch.resumption.end + 1.0 / 30; t < 2.2; t += 1.0 / 30)
    EXPECT_TRUE(same_pose(pose_at(*d.state.performance.rough_cut, t),
                          pose_at(*walk.state.performance.rough_cut, t)))
        << t;
  const quality::GoalResult* palm = goal(d, "2.palm");
  ASSERT_NE(palm, nullptr);
  EXPECT_TRUE(palm->met);
  EXPECT_LT(palm->error, 1.0);  // mm
  expect_no_pop(d, walk);
}

TEST(LayerStream, EveryInvalidStreamIsAClearError) {
  expect_error([] { direct_script(stream(kWatch, {"check-watch start=at:2.2"})); },
               "layer 1 ('check-watch'): its action 2 ('check-watch') would begin at 2.2 s, "
               "before action 1 lets go at 2.6 s");
  expect_error([] { stream(kWatch, {"reach target=0.4,1.1,2 groups=Right_Arm"}); },
               "plays on the groups its first action took");
  Script s = script_of({kWalk});
  ActionWords w = action_words("check-watch");
  w.layered = true;
  w.layer_then = true;
  expect_error([&] { add_layer(s, w); },
               "'check-watch' continues a layer's stream, but no layer is on action 1 ('walk')");
}

}  // namespace
}  // namespace shaker::script::test
