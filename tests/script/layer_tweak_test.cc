// Tweaks on layered actions (thesis 7.4.2 with 6.2): attached to a layer's action in its
// canonical time, they follow it when the layer's timing changes; a tweak-only edit of a layered
// script runs no motion model; a tweak on a layered action the script lacks is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.h"
#include "director_fixture.h"

namespace shaker::script::test {
namespace {

constexpr double kFps = 30.0;

Script layered_with(const std::string& layer, const std::vector<std::string>& tweaks) {
  Script s = script_of({"walk path=0,4"});
  ActionWords w = action_words(layer);
  w.layered = true;
  add_layer(s, w);
  for (const std::string& t : tweaks) s.tweaks.push_back(parse_tweak(t, humanoid()));
  return s;
}

double on_frame(double t) { return std::round(t * kFps) / kFps; }

const size_t kBicep = size_t(humanoid().bodypart_index("L_Bicep"));

// The layered action's instant at `canonical`, on a frame, and the keyed joint's angle there from
// the rough-cut's turned by 10 degrees about Z (degrees).
std::pair<double, double> key_at(const Directed& d, double canonical) {
  const double t = on_frame(d.state.performance.layered.at(0).clock().seconds(canonical));
  const Quat want = pose_at(*d.state.performance.rough_cut, t).rotations[kBicep] *
                    quat_exp(glm::radians(Vec3{0.0, 0.0, 10.0}));
  return {t,
          angle_between(pose_at(*d.state.final_cut->clip, t).rotations[kBicep], want) * kRadToDeg};
}

constexpr const char* kKey = "key:L1:1.5:L_Bicep:rotate=0,0,10";

TEST(LayerTweak, AKeyOnALayeredActionFollowsItWhenTheLayerMoves) {
  const Directed early =
      direct_script(layered_with("check-watch groups=Left_Arm start=0.5", {kKey}));
  const Directed late =
      direct_script(layered_with("check-watch groups=Left_Arm start=1.0", {kKey}));
  const auto [t_early, err_early] = key_at(early, 1.5);
  const auto [t_late, err_late] = key_at(late, 1.5);
  EXPECT_NEAR(t_late - t_early, 0.5, 1.0 / kFps + 1e-9);  // the key moved with its action
  EXPECT_LT(err_early, 0.1);
  EXPECT_LT(err_late, 0.1);
  // Only the tweak turns it: without it the final-cut's bicep is the rough-cut's there.
  const Directed plain = direct_script(layered_with("check-watch groups=Left_Arm start=0.5", {}));
  EXPECT_GT(angle_between(pose_at(*plain.state.final_cut->clip, t_early).rotations[kBicep],
                          pose_at(*early.state.final_cut->clip, t_early).rotations[kBicep]) *
                kRadToDeg,
            5.0);
  EXPECT_LT(early.metrics.skate_mm, 1.0);
}

TEST(LayerTweak, ATweakOnlyEditOfALayeredScriptRunsNoMotionModel) {
  Script s = layered_with("check-watch groups=Left_Arm start=0.5", {});
  const motion::EmptyWorld world;
  DirectorState state;
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 3);  // the walk; the check-watch probed for its lead, then run
  s.tweaks.push_back(parse_tweak(kKey, humanoid()));
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 0);
  EXPECT_EQ(state.stats.placed, 0);
  EXPECT_EQ(state.stats.solved, 1);
  const Directed fresh = direct_script(s);  // the same bytes as directing it afresh
  const SampledFrames &a = state.final_cut->clip->frames(),
                      &b = fresh.state.final_cut->clip->frames();
  EXPECT_EQ(a.root, b.root);
  EXPECT_EQ(a.rotations, b.rotations);
  // A changed layer is placed again.
  s.layers[0].spec.start.value = 0.6;
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 2);
  EXPECT_EQ(state.stats.solved, 1);
}

TEST(LayerTweak, ATweakOnALayeredActionTheScriptLacksIsAClearError) {
  expect_error(
      [] { direct_script(layered_with("check-watch", {"key:L2:1:L_Bicep:rotate=0,0,5"})); },
      "tweak 1 (key): it is attached to layer 2's action 1, which the script lacks");
  expect_error(
      [] { direct_script(layered_with("check-watch", {"key:L1.2:1:L_Bicep:rotate=0,0,5"})); },
      "layer 1's action 2, which the script lacks");
  expect_error(
      [] { direct_script(layered_with("check-watch", {"key:L1:9:L_Bicep:rotate=0,0,5"})); },
      "canonical time 9 is outside layer 1's action 1 ('check-watch')'s 0..");
  for (const char* bad :
       {"key:L0:1:L_Bicep", "key:L1.0:1:L_Bicep", "key:Lx:1:L_Bicep", "key:L:1:L_Bicep"})
    expect_error([&] { parse_tweak(bad, humanoid()); }, "(or LLAYER[.N])");
  EXPECT_EQ(*parse_tweak("key:L2.3:1:L_Bicep:rotate=0,0,5", humanoid()).layer, 1);
  EXPECT_EQ(parse_tweak("key:L2.3:1:L_Bicep:rotate=0,0,5", humanoid()).action, 2);
}

}  // namespace
}  // namespace shaker::script::test
