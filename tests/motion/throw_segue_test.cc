// A throw and a reach segued from whatever the action before left (issue 14's balls-at-a-box):
// each stands on the feet where they are (motion/stance.h's frame_over_feet), not under the
// root — after a crouching reach the hips are 15 cm behind the feet, and after a throw's
// follow-through they face 51 degrees from where the feet do.
#include <gtest/gtest.h>

#include <cmath>

#include "../script/director_fixture.h"
#include "motion/stance.h"
#include "skeleton/humanoid.h"

namespace shaker::motion {
namespace {

TEST(FrameOverFeet, TheRestStanceIsTheOriginAndACrouchKeepsItOverTheFeet) {
  const CharacterModel& m = humanoid();
  Pose p = m.rest_pose();
  EXPECT_TRUE(stands_on_floor(m, p, 0.0));
  EXPECT_NEAR(stance_facing(m, p), 0.0, 1e-12);
  const ActorFrame rest = frame_over_feet(m, p, 0.0, 0.0);
  EXPECT_NEAR(glm::length(rest.origin), 0.0, 1e-12);
  // The whole body moved 0.3 m along +X and turned 40 degrees: the frame follows the feet.
  const ActorFrame moved{{0.3, 0.0, 0.0}, 40.0 * kDegToRad};
  p.root = moved.to_world(p.root);
  p.rotations[0] = moved.rotation() * p.rotations[0];
  EXPECT_NEAR(stance_facing(m, p), 40.0 * kDegToRad, 1e-9);
  const ActorFrame f = frame_over_feet(m, p, stance_facing(m, p), 0.0);
  EXPECT_NEAR(glm::length(f.origin - moved.origin), 0.0, 1e-9);
  // Raised 5 cm: no longer standing on the floor.
  p.root.y += 0.05;
  EXPECT_FALSE(stands_on_floor(m, p, 0.0));
}

// The hero's two picks and throws (the balls on a stool at his right foot, the box 6 m ahead on
// a platform): before the frames stood over the feet the centre of mass left the support polygon
// for 137 frames (5.3 cm behind the heels during the first throw) and the second reach stepped
// round to face 51 degrees left, its ball out of reach (clamped 20 cm short).
TEST(ThrowSegue, PicksAndThrowsStandOnTheFeet) {
  const script::test::Directed d = script::test::direct_script(
      {"reach target=-0.35,0.485,0.5 hand=right", "throw target=0,1.4,6",
       "reach target=-0.35,0.485,0.38 hand=right", "throw target=0,1.4,6"});
  for (const quality::GoalResult& g : d.metrics.goals) EXPECT_TRUE(g.met) << g.name;
  EXPECT_EQ(d.metrics.com_outside_frames, 0);
  EXPECT_LT(d.metrics.pop_ratio, 2.0) << d.metrics.pop.handle;
  EXPECT_LT(d.metrics.skate_mm, 1.0);
  EXPECT_EQ(d.metrics.limit_violations, 0);
  const script::PerformedAction& reach2 = d.state.performance.actions[2];
  for (const std::string& r : reach2.output.reports) {
    EXPECT_EQ(r.find("beyond"), std::string::npos) << r;
    EXPECT_EQ(r.find("step inserted"), std::string::npos) << r;
  }
  // Its palm on its ball at touch.
  for (const quality::GoalResult& g : d.metrics.goals) {
    if (g.name.starts_with("3.")) {
      EXPECT_LT(g.error, 1.0) << g.name;
    }
  }
}

}  // namespace
}  // namespace shaker::motion
