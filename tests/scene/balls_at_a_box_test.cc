// balls-at-a-box (issue 14's user-test story) meets its goals with the quality bounds: both
// reaches' palms on their balls, two throws that miss because the box hops, and the head-shake
// the second landing fires; the centre of mass over the planted feet throughout.
#include <gtest/gtest.h>

#include <algorithm>

#include "scene/run_scene.h"
#include "scene/sandbox_loop.h"
#include "scene/scene_file.h"
#include "scene/scene_metrics.h"
#include "scene/scene_world.h"
#include "skeleton/humanoid.h"

namespace shaker::scene {
namespace {

const std::string kSource = SHAKER_SOURCE_DIR;

TEST(BallsAtABox, MeetsItsGoalsWithTheQualityBounds) {
  static motion::StyleLibrary styles(kSource + "/styles", humanoid());
  const SceneModel model =
      load_scene(kSource + "/scenes/balls-at-a-box.toml", {kSource + "/styles", {}});
  SceneState state = prepare_state(model);
  script::DirectorOptions o;
  o.fps = model.fps;
  run_sandbox(model, styles, state, o);
  const SceneFigures f = measure_scene(model, state, {});
  ASSERT_EQ(f.actors.size(), 1u);
  const ActorFigures& hero = f.actors[0];
  for (const quality::GoalResult& g : hero.metrics.goals) EXPECT_TRUE(g.met) << g.name;
  EXPECT_LT(hero.metrics.skate_mm, 1.0);
  EXPECT_LT(hero.metrics.penetration_mm, 5.0);
  EXPECT_EQ(hero.metrics.limit_violations, 0);
  // Was 3.00 at the eyes in the second throw and 137 frames with the centre of mass outside
  // (the throws' frames under the root, not over the feet: motion/stance.h's frame_over_feet).
  EXPECT_LT(hero.metrics.pop_ratio, 2.0) << hero.metrics.pop.handle;
  EXPECT_EQ(hero.metrics.com_outside_frames, 0);
  // The head-shake after the second miss (ball2's landing), the box hopping from both balls.
  std::vector<std::string> models;
  for (const ActionFigures& a : hero.actions) models.push_back(a.model);
  EXPECT_EQ(models, (std::vector<std::string>{"peer", "peer", "reach", "throw", "reach", "throw",
                                              "head-shake"}));
  ASSERT_TRUE(state.bodies);
  // Each reach takes its ball at its touch (the second reach no longer ends 20 cm short of its
  // ball, leaving the second throw to take it at its start).
  const std::vector<script::PerformedAction>& done = state.actors[0].director.performance.actions;
  std::vector<double> grasps;
  for (const physics::Connection& c : state.bodies->connections)
    if (c.kind == physics::ConnectionKind::kGrasp) grasps.push_back(c.t);
  ASSERT_EQ(grasps.size(), 2u);
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(grasps[size_t(k)], done[size_t(2 + 2 * k)].output.key_times[1].seconds, 1e-6)
        << "reach" << k + 1;
  // After a release the ball never touches the hand that let it go: the follow-through touched
  // it 29 ms after each release (the gap closed 5 cm from the wrist while the fingers were
  // nearer).
  std::vector<double> releases;
  for (const physics::Connection& c : state.bodies->connections)
    if (c.kind == physics::ConnectionKind::kRelease) releases.push_back(c.t);
  ASSERT_EQ(releases.size(), 2u);
  for (const physics::ContactEvent& e : state.bodies->events) {
    const double released = e.a == "ball1" ? releases[0] : releases[1];
    EXPECT_FALSE(e.b == "hero.R_Hand" && e.t > released) << e.a << " touches the hand at " << e.t;
  }
  int dodges = 0;
  for (const FiredRecord& r : state.bodies->fired) dodges += r.name == "box-dodges";
  EXPECT_EQ(dodges, 2);
}

}  // namespace
}  // namespace shaker::scene
