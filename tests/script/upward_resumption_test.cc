// Upward resumptions (thesis 6.2.3.3): an action beneath a layer interrupted while the layer
// plays on, and the script's references to later actions kept through the interrupt.
#include <gtest/gtest.h>

#include <cmath>

#include "director_fixture.h"
#include "script/resynthesis.h"
#include "script/script_edits.h"

namespace shaker::script::test {
namespace {

constexpr double kFps = 30.0;
constexpr const char* kWatch =
    "check-watch start=goal:1.5 groups=Left_Arm,Head_Neck,Torso:blend:0.5";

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

}  // namespace
}  // namespace shaker::script::test
