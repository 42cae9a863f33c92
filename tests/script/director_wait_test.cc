// An action's not_before (a scene's `after`): the first action holds its first pose until then,
// a later one's predecessor holds at its exit; the waits follow a changed not_before.
#include <gtest/gtest.h>

#include "director_fixture.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::script::test {
namespace {

// The palm in the final-cut, or in the rough-cut (where a pause holds exactly: the final-cut's
// displacements are interpolated between the constraint engine's keys across it).
Vec3 palm_at(const Directed& d, double t, bool rough = false) {
  Pose p = humanoid().rest_pose();
  if (rough) {
    d.state.performance.rough_cut->pose(t, p);
  } else {
    d.state.final_cut->clip->pose(t, p);
  }
  const Handle& h = humanoid().handle("L_Hand.palm");
  return world_point(humanoid(), p, h.bodypart, h.point);
}

TEST(DirectorWait, TheFirstActionHoldsItsFirstPoseUntilItsNotBefore) {
  const Directed plain = direct_script(std::vector<std::string>{"check-watch"});
  Script s = script_of({"check-watch"});
  s.actions[0].not_before = 1.5;
  const Directed d = direct_script(s);
  const PerformedAction& a = d.state.performance.actions[0];
  // Every key-time after the first arrives 1.5 s later; nothing moves before 1.5 s.
  const PerformedAction& p = plain.state.performance.actions[0];
  ASSERT_EQ(a.output.key_times.size(), p.output.key_times.size());
  for (size_t k = 1; k < a.output.key_times.size(); ++k)
    EXPECT_NEAR(a.output.key_times[k].seconds, p.output.key_times[k].seconds + 1.5, 1e-9) << k;
  EXPECT_NEAR(glm::length(palm_at(d, 0.0, true) - palm_at(d, 1.5, true)), 0.0, 1e-9);
  EXPECT_LT(glm::length(palm_at(d, 0.0) - palm_at(d, 1.5)), 1e-3);
  EXPECT_NEAR(glm::length(palm_at(d, 1.5 + 0.8) - palm_at(plain, 0.8)), 0.0, 2e-3);
  EXPECT_EQ(d.metrics.limit_violations, 0);
  EXPECT_LT(d.metrics.skate_mm, 1.0);
  EXPECT_LT(d.metrics.pop_ratio, 2.0);
}

TEST(DirectorWait, ALaterActionsPredecessorHoldsAtItsExitUntilItsNotBefore) {
  const Directed plain = direct_script({"check-watch", "reach target=0.3,1.25,0.45"});
  const double natural = plain.state.transitions[1]->interval.start;
  Script s = script_of({"check-watch", "reach target=0.3,1.25,0.45"});
  s.actions[1].not_before = natural + 1.0;
  const Directed d = direct_script(s);
  EXPECT_NEAR(d.state.transitions[1]->interval.start, natural + 1.0, 1e-9);
  // The watch is held at its exit (its release, `lower`) over the wait.
  EXPECT_NEAR(glm::length(palm_at(d, natural, true) - palm_at(d, natural + 1.0, true)), 0.0, 1e-9);
  // In the final-cut the gaze's release key drifts the hand over the wait, slowly.
  EXPECT_LT(glm::length(palm_at(d, natural) - palm_at(d, natural + 1.0)), 0.02);
  ASSERT_TRUE(d.metrics.goal_error_mm);
  EXPECT_LT(*d.metrics.goal_error_mm, 10.0);
  EXPECT_LT(d.metrics.skate_mm, 1.0);
  EXPECT_LT(d.metrics.pop_ratio, 2.0);
}

TEST(DirectorWait, ANotBeforeAlreadyPassedChangesNothing) {
  const Directed plain = direct_script({"check-watch", "reach target=0.3,1.25,0.45"});
  Script s = script_of({"check-watch", "reach target=0.3,1.25,0.45"});
  s.actions[1].not_before = 0.5;
  const Directed d = direct_script(s);
  EXPECT_EQ(d.state.transitions[1]->interval.start, plain.state.transitions[1]->interval.start);
  EXPECT_EQ(d.metrics.frames, plain.metrics.frames);
}

TEST(DirectorWait, AChangedNotBeforeReplacesThePredecessorWithoutReExecutingIt) {
  Script s = script_of({"check-watch", "reach target=0.3,1.25,0.45"});
  Directed d{s, {}, {}, {}};
  const motion::EmptyWorld world;
  direct(d.script, library(), world, d.state);
  const double first = d.state.transitions[1]->interval.start;
  d.script.actions[1].not_before = first + 0.5;
  direct(d.script, library(), world, d.state);
  EXPECT_NEAR(d.state.transitions[1]->interval.start, first + 0.5, 1e-9);
  EXPECT_EQ(d.state.stats.placed, 2);    // the watch re-placed (its wait), the reach after it
  EXPECT_EQ(d.state.stats.executed, 1);  // the reach starts later; the watch is cached
}

}  // namespace
}  // namespace shaker::script::test
