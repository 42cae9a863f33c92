// A reference to an actor directed after the one that reads it (issue 13): two actors who aim at
// each other cannot both be directed after the other, so the first one's first pass reads the
// other's start pose; the scene passes again until every reading is where the handle is when the
// reader's goal is due.
#include <gtest/gtest.h>

#include "scene/coordination.h"
#include "scene/run_scene.h"
#include "scene/scene_world.h"
#include "scene_fixture.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::scene {
namespace {

using namespace fixture;

// They look at each other, so ann (first in the file) is directed first; bob walks 2 m on and turns
// to her before he looks back, while she turns her gaze to his eyes.
const char* kWatcher = R"(version = 1
[[actor]]
name = "ann"
position = [-1.5, 0, 1]
facing = 90
  [[actor.action]]
  id = "look"
  model = "peer"
  target = "bob.Head.eyes"
[[actor]]
name = "bob"
position = [1, 0, -1]
  [[actor.action]]
  id = "stroll"
  model = "walk"
  path = [[0, 2], [-0.5, 2]]
  [[actor.action]]
  id = "back"
  model = "peer"
  target = "ann.Head.eyes"
)";

TEST(MovingReference, AReaderDirectedFirstSeesTheHandleWhereItIsWhenItsGoalIsDue) {
  static motion::StyleLibrary styles(kStyles, humanoid());
  const SceneModel model = parse_text(kWatcher);
  ASSERT_EQ(actor_order(model), (std::vector<int>{0, 1}));  // the file's order
  SceneState state = prepare_state(model);
  script::DirectorOptions o;
  o.fps = model.fps;
  run_scene(model, styles, state, o);
  EXPECT_GE(state.passes, 2);  // the first pass read bob's start pose

  const Handle& eyes = humanoid().handle("Head.eyes");
  auto eyes_of = [&](int actor, double t) {
    return world_point(humanoid(), actor_pose(model, state, actor, t), eyes.bodypart, eyes.point);
  };
  for (const auto& [reader, action, other] : {std::tuple{0, 0, 1}, std::tuple{1, 1, 0}}) {
    const script::PerformedAction& look =
        state.actors[size_t(reader)].director.performance.actions[size_t(action)];
    ASSERT_EQ(look.output.goals.size(), 1u);
    const double due = look.output.key_times[size_t(look.output.goals[0].canonical)].seconds;
    EXPECT_LT(glm::length(look.output.goals[0].target - eyes_of(other, due)), 0.01) << reader;
  }
  // He has walked on by the time she looks: her first pass's reading was 2 m off.
  const script::PerformedAction& hers = state.actors[0].director.performance.actions[0];
  const double due = hers.output.key_times[size_t(hers.output.goals[0].canonical)].seconds;
  EXPECT_GT(glm::length(eyes_of(1, due) - eyes_of(1, 0.0)), 0.3);
}

}  // namespace
}  // namespace shaker::scene
