// Holds (thesis 6.3.2): a group kept in the pose an action reached across the actions after it,
// then handed back by a resumption; their words and errors.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include "core/error.h"
#include "director_fixture.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::script::test {
namespace {

constexpr const char* kReach = "reach target=-0.35,1.0,0.4 hand=right hold=Right_Arm";

Vec3 palm(const Clip& c, double t) {
  Pose p;
  c.pose(t, p);
  const Handle& h = humanoid().handle("R_Hand.palm");
  return world_point(humanoid(), p, h.bodypart, h.point);
}

TEST(Hold, TheHeldArmKeepsThePoseTheReachReachedAcrossTheNextActions) {
  const Directed d =
      direct_script({std::string(kReach) + " hold-until=2", "peer target=1.5,1.6,2", "shrug"});
  ASSERT_EQ(d.state.holds.size(), 1u);
  const PlacedLayer& h = d.state.holds[0];
  const PerformedAction& reach = d.state.performance.actions[0];
  const PerformedAction& peer = d.state.performance.actions[1];
  EXPECT_NEAR(h.body.start, reach.clock().seconds(1.0), 0.5 / 30);  // its touch
  EXPECT_NEAR(h.body.end, peer.window.end, 0.5 / 30);
  EXPECT_GT(h.resumption.duration(), 0.4);
  // The arm's rotations are the touch's all through the hold, bit for bit.
  Pose at_touch, later;
  d.state.performance.rough_cut->pose(h.body.start, at_touch);
  const int arm = humanoid().group_index("Right_Arm");
  for (double t : {h.body.start + 0.5, 0.5 * (h.body.start + h.body.end), h.body.end}) {
    d.state.performance.rough_cut->pose(t, later);
    for (int b : humanoid().group_members(arm))
      EXPECT_EQ(later.rotations[size_t(b)], at_touch.rotations[size_t(b)]) << b << " at " << t;
  }
  // The hand stays near the handle while the body peers (within 5 cm), and the feet stay put.
  for (double t = h.body.start; t <= h.body.end; t += 0.1)
    EXPECT_LT(glm::length(palm(*d.state.final_cut->clip, t) -
                          palm(*d.state.final_cut->clip, h.body.start)),
              0.05)
        << t;
  EXPECT_LT(d.metrics.skate_mm, 1.0);
  EXPECT_LT(transition_boundary_pop(d), 2.0);
}

TEST(Hold, AHoldWithoutReleaseLastsToTheEnd) {
  const Directed d = direct_script({kReach, "peer target=1.5,1.6,2"});
  const PlacedLayer& h = d.state.holds.at(0);
  EXPECT_DOUBLE_EQ(h.body.end, d.state.performance.rough_cut->interval().end);
  EXPECT_EQ(h.resumption.duration(), 0.0);
}

TEST(Hold, EveryInvalidHoldIsAClearError) {
  expect_error([] { script_of({"reach hold=Right_Arn"}); }, "did you mean 'Right_Arm'");
  expect_error([] { script_of({"reach hold=Right_Arm:blend:0.5"}); }, "a hold keeps the pose");
  expect_error([] { script_of({"reach hold-until=2"}); }, "need hold=GROUPS");
  expect_error([] { script_of({"reach hold=Right_Arm hold-until=zero"}); },
               "expected the number of a later action");
  expect_error(
      [] {
        direct_script({"reach hold=Right_Arm hold-until=1", "shrug"});
      },
      "hold 1: hold-until: expected a later action, 2..2, found 1");
  expect_error(
      [] {
        direct_script({"reach hold=Right_Arm hold-at=tuch", "shrug"});
      },
      "has no key-time 'tuch'");
}

}  // namespace
}  // namespace shaker::script::test
