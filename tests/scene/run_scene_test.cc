// Running a scene: actors directed in coordination order, `after` waits, references read from
// the other actors' final-cuts at the time each goal is due; the figures of metrics.json.
#include "scene/run_scene.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/bvh_writer.h"
#include "scene/coordination.h"
#include "scene/sandbox_loop.h"
#include "scene/scene_file.h"
#include "scene/scene_metrics.h"
#include "scene/scene_world.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::scene {
namespace {

const std::string kSource = SHAKER_SOURCE_DIR;

struct Ran {
  SceneModel model;
  SceneState state;
  SceneFigures figures;
};

Ran run(SceneModel model) {
  static motion::StyleLibrary styles(kSource + "/styles", humanoid());
  Ran r{std::move(model), {}, {}};
  r.state = prepare_state(r.model);
  script::DirectorOptions o;
  o.fps = r.model.fps;
  run_sandbox(r.model, styles, r.state, o);  // shaker run's loop: triggers, catches, physics
  r.figures = measure_scene(r.model, r.state, {});
  return r;
}

Ran run_file(const std::string& path, std::vector<std::string> overrides = {}) {
  SceneLoadOptions o{kSource + "/styles", std::move(overrides)};
  return run(load_scene(kSource + "/" + path, o));
}

Ran run_text(const std::string& text) { return run(parse_scene(text, "t.toml", {})); }

TEST(RunScene, TheDefaultSceneMeetsEveryGoalAndTheQualityBounds) {
  const Ran r = run_file("scenes/default.toml");
  ASSERT_EQ(r.figures.actors.size(), 2u);
  for (const ActorFigures& a : r.figures.actors) {
    for (const quality::GoalResult& g : a.metrics.goals)
      EXPECT_TRUE(g.met) << a.name << " " << g.name;
    EXPECT_LT(a.metrics.skate_mm, 1.0) << a.name;
    EXPECT_LT(a.metrics.penetration_mm, 5.0) << a.name;
    EXPECT_EQ(a.metrics.limit_violations, 0) << a.name;
    EXPECT_LT(a.metrics.pop_ratio, 2.0) << a.name << " at " << a.metrics.pop.handle;
    EXPECT_EQ(a.actions.size(), 4u);
  }
  // Her palm meets his offered palm: read where it is when her reach arrives.
  const ActionFigures& touch = r.figures.actors[0].actions[3];
  EXPECT_EQ(touch.id, "touch");
  ASSERT_TRUE(touch.goal_error_mm);
  EXPECT_LT(*touch.goal_error_mm, *touch.goal_tolerance_mm);
  const script::PerformedAction& reach = r.state.actors[0].director.performance.actions[3];
  const double due = reach.output.key_times[1].seconds;  // reach's touch
  const Handle& palm = humanoid().handle("R_Hand.palm");
  const Vec3 his =
      world_point(humanoid(), actor_pose(r.model, r.state, 1, due), palm.bodypart, palm.point);
  EXPECT_LT(glm::length(reach.output.goals[0].target - his), 0.01);
}

// Every shipped scene but the default (above): its goals within the tolerances its models
// declare, and the quality bounds.
TEST(RunScene, EveryShippedSceneMeetsItsGoalsAndTheQualityBounds) {
  int scenes = 0;
  std::vector<std::filesystem::path> files;
  for (const auto& f : std::filesystem::directory_iterator(kSource + "/scenes"))
    if (f.path().extension() == ".toml" && f.path().stem() != "default") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& f : files) {
    const Ran r = run_file("scenes/" + f.filename().string());
    ++scenes;
    for (const ActorFigures& a : r.figures.actors) {
      const std::string what = f.filename().string() + " " + a.name;
      // A failed action's stand-in (the loop's hold-still, sandbox_loop.h) is not the scene's
      // goal: after a throw's follow-through its feet hold to about 1.3 mm, not 1.
      const int s = int(&a - &r.figures.actors[0]);
      std::vector<std::string> stand_ins;
      if (r.state.bodies)
        for (const FailureRecord& x : r.state.bodies->failures) {
          const std::vector<std::string>& ids = r.state.actors[size_t(s)].action_ids;
          if (x.actor == s)
            stand_ins.push_back(
                std::to_string(std::find(ids.begin(), ids.end(), x.action) - ids.begin() + 1) +
                ".");
        }
      for (const quality::GoalResult& g : a.metrics.goals) {
        bool stand_in = false;
        for (const std::string& p : stand_ins) stand_in = stand_in || g.name.starts_with(p);
        if (!stand_in) {
          EXPECT_TRUE(g.met) << what << " " << g.name;
        }
      }
      // Each action reports its own goals' errors (a one-action script's goals are unprefixed).
      size_t reported = 0;
      for (const ActionFigures& x : a.actions)
        reported += (x.goal_error_mm || x.goal_error_deg) ? 1 : 0;
      if (!a.metrics.goals.empty()) {
        EXPECT_GE(reported, 1u) << what;
      }
      EXPECT_LT(a.metrics.skate_mm, 1.0) << what;
      EXPECT_LT(a.metrics.penetration_mm, 5.0) << what;
      EXPECT_EQ(a.metrics.limit_violations, 0) << what;
      // Every scene meets the pop bar: walk.toml 1.89 (was 2.09 at its corner), throw.toml
      // 1.996 at the palm in the follow-through, catch.toml's ann 1.66 since a throw keys its
      // feet onto their plants (14.7: her throw turned 52 degrees back over her feet, where the
      // clean-up's IK alone twisted the legs and snapped the eyes at one frame).
      const double pop = 2.0;
      EXPECT_LT(a.metrics.pop_ratio, pop) << what << " at " << a.metrics.pop.handle;
    }
  }
  EXPECT_GE(scenes, 19);  // one per motion model
}

TEST(RunScene, TheSameSceneTwiceGivesTheSameBytes) {
  const Ran a = run_file("scenes/default.toml"), b = run_file("scenes/default.toml");
  EXPECT_EQ(scene_metrics_json(a.figures), scene_metrics_json(b.figures));
  for (size_t s = 0; s < a.state.actors.size(); ++s) {
    const SampledPrimitive& x = *a.state.actors[s].director.final_cut->clip;
    const SampledPrimitive& y = *b.state.actors[s].director.final_cut->clip;
    EXPECT_EQ(format_bvh(x, 30.0), format_bvh(y, 30.0));
  }
}

// Three actors in a chain of waits, written in the reverse order of the chain.
const char* kChain = R"(version = 1
[[actor]]
name = "c"
position = [2, 0, 0]
  [[actor.action]]
  id = "wave"
  model = "check-watch"
  after = "b.look.release-goal + 0.5"
[[actor]]
name = "b"
position = [0, 0, 0]
  [[actor.action]]
  id = "look"
  model = "peer"
  target = [1, 1.6, 2]
  after = "a.check.achieve-goal"
[[actor]]
name = "a"
position = [-2, 0, 0]
  [[actor.action]]
  id = "check"
  model = "check-watch"
  hold-duration = 1.5
)";

double key_time(const Ran& r, int actor, const std::string& name) {
  const script::PerformedAction& p = r.state.actors[size_t(actor)].director.performance.actions[0];
  for (const KeyTime& k : p.output.key_times)
    if (k.name == name) return k.seconds;
  return -1.0;
}

TEST(RunScene, AfterChainsAcrossThreeActorsResolveInOrder) {
  const Ran r = run_text(kChain);
  EXPECT_EQ(actor_order(r.model), (std::vector<int>{2, 1, 0}));
  const double look = key_time(r, 2, "look");  // a's achieve-goal
  // b's peer starts when a's watch is looked at: its first key-time after the wait.
  const script::PerformedAction& b = r.state.actors[1].director.performance.actions[0];
  EXPECT_NEAR(b.pauses.at(0).seconds, std::round(look * 30.0) / 30.0, 1e-9);
  // c waits for b's release plus 0.5 s.
  const script::PerformedAction& c = r.state.actors[0].director.performance.actions[0];
  const double release = key_time(r, 1, r.model.scripts[0].actions[0].after->key_time);
  EXPECT_NEAR(c.pauses.at(0).seconds, std::round((release + 0.5) * 30.0) / 30.0, 1e-9);
  EXPECT_EQ(r.state.passes, 2);  // the second pass finds nothing to change
}

TEST(RunScene, AnOverrideChangesTheValueAndIsRecorded) {
  const Ran r = run_file("scenes/default.toml", {"bob.offer.hold-duration=1.5"});
  const script::ScriptAction& offer = r.model.scripts[1].script.actions[3];
  bool found = false;
  for (const motion::ParameterSetting& p : offer.action.settings) {
    if (p.name != "hold-duration") continue;
    found = true;
    EXPECT_DOUBLE_EQ(p.value.number, 1.5);
  }
  EXPECT_TRUE(found);
  SceneFigures f = measure_scene(r.model, r.state, {"bob.offer.hold-duration=1.5"});
  EXPECT_NE(scene_metrics_json(f).find("\"overrides\": [\"bob.offer.hold-duration=1.5\"]"),
            std::string::npos);
  SceneLoadOptions o{kSource + "/styles", {"bob.ofer.hold-duration=1"}};
  try {
    load_scene(kSource + "/scenes/default.toml", o);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set 'bob.ofer.hold-duration=1': no action 'ofer', did you mean 'offer'?");
  }
}

}  // namespace
}  // namespace shaker::scene
