// A scene's triggers carried out without physics: a time trigger at 1.0 s interrupts hero's
// reach with a peer at bob, and bob's watch reaching its release-goal starts bob's own peer
// after it. Each edited actor keeps every frame before its trigger and meets its new goal; the
// frames loop as the physics loop will (facts, evaluate_triggers, apply_trigger_actions).
#include "scene/scene_triggers.h"

#include <gtest/gtest.h>

#include <cstring>

#include "quality/action_metrics.h"
#include "scene/run_scene.h"
#include "scene/scene_file.h"
#include "scene/scene_world.h"
#include "scene/trigger_loop.h"
#include "scene_fixture.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::scene {
namespace {

using namespace fixture;

const char* kScene = R"(version = 1
[[actor]]
name = "hero"
  [[actor.action]]
  id = "grab"
  model = "reach"
  target = [0.35, 1.2, 0.45]
  hold-duration = 1.5
[[actor]]
name = "bob"
position = [1.5, 0, 2]
facing = 180
  [[actor.action]]
  id = "watch"
  model = "check-watch"
[[trigger]]
name = "look-up"
  [[trigger.when]]
  kind = "time"
  at = 1.0
  [[trigger.do]]
  kind = "start-action"
  actor = "hero"
  mode = "interrupt"
  action = {id = "notice", model = "peer", target = "bob.Head.eyes"}
[[trigger]]
name = "watch-done"
  [[trigger.when]]
  kind = "key-time"
  key-time = "bob.watch.release-goal"
  [[trigger.do]]
  kind = "start-action"
  actor = "bob"
  action = {id = "back", model = "peer", target = "hero.Head.eyes"}
)";

struct Loop {
  SceneModel scene = parse_text(kScene, "t.toml");
  motion::StyleLibrary styles{kStyles, humanoid()};
  SceneState state = prepare_state(scene);
  script::DirectorOptions options;
  std::vector<ScriptEditRecord> edits;
  std::vector<FiredTrigger> fired;

  Loop() { run_scene(scene, styles, state, options); }

  // Every frame to the scene's end, which the edits move.
  void run() {
    TriggerLog log = run_triggers(scene, styles, state, options);
    fired = std::move(log.fired);
    edits = std::move(log.edits);
  }
};

void expect_same_prefix(const SampledPrimitive& a, const SampledPrimitive& b, int frames) {
  const SampledFrames &x = a.frames(), &y = b.frames();
  ASSERT_GE(x.frame_count, frames);
  ASSERT_GE(y.frame_count, frames);
  EXPECT_EQ(std::memcmp(x.root.data(), y.root.data(), sizeof(Vec3) * size_t(frames)), 0);
  const size_t n = size_t(humanoid().bodypart_count()) * size_t(frames);
  EXPECT_EQ(std::memcmp(x.rotations.data(), y.rotations.data(), sizeof(Vec3) * n), 0);
}

quality::Metrics metrics_of(const Loop& l, int actor, const TimeInterval& span) {
  const ActorRun& run = l.state.actors[size_t(actor)];
  const quality::ActorMeasureInputs all = quality::actor_measure_inputs(
      run.script.actor, run.director.performance, *run.director.final_cut);
  const quality::ActorMeasureInputs part = quality::slice_measure_inputs(all, span);
  return quality::measure_motion(part.motion, part.plants, part.goals);
}

TEST(SceneTriggers, ATimeTriggerInterruptsAndAKeyTimeTriggerAppends) {
  Loop l;
  const auto hero_before = l.state.actors[0].director.final_cut->clip;
  const auto bob_before = l.state.actors[1].director.final_cut->clip;
  const script::PerformedAction& watch = l.state.actors[1].director.performance.actions[0];
  const double lower = script::transition_start(watch, 0.0, l.options.fps);
  l.run();
  // Each fired once (max-count 1), though their conditions' facts went on; the records follow
  // the frames.
  ASSERT_EQ(l.fired.size(), 2u);
  ASSERT_EQ(l.edits.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const bool hero_edit = l.edits[i].trigger == "look-up";
    EXPECT_EQ(l.edits[i].actor, hero_edit ? 0 : 1);
    EXPECT_EQ(l.edits[i].from, hero_edit ? 1.0 : std::round(lower * 30) / 30);
    EXPECT_EQ(l.fired[i].name, l.edits[i].trigger);
  }
  const ActorRun& hero = l.state.actors[0];
  const ActorRun& bob = l.state.actors[1];
  EXPECT_EQ(hero.action_ids, (std::vector<std::string>{"grab", "notice"}));
  EXPECT_EQ(bob.action_ids, (std::vector<std::string>{"watch", "back"}));
  expect_same_prefix(*hero_before, *hero.director.final_cut->clip, 30);
  expect_same_prefix(*bob_before, *bob.director.final_cut->clip, int(std::lround(lower * 30)));
  // hero's peer begins at 1.0 s and meets its gaze at bob's eyes; no pop at 1.0 s.
  EXPECT_EQ(hero.director.performance.actions[1].window.start, 1.0);
  const quality::Metrics all = metrics_of(l, 0, {0.0, 100.0});
  int gazes = 0;
  for (const quality::GoalResult& g : all.goals) {
    if (!g.name.starts_with("2.")) continue;
    ++gazes;
    EXPECT_TRUE(g.met) << g.name << " " << g.error;
    EXPECT_GT(g.frame, 30);
  }
  EXPECT_GT(gazes, 0);
  EXPECT_LT(metrics_of(l, 0, {0.8, 1.2}).pop_ratio, 2.0);
  EXPECT_LT(metrics_of(l, 1, {lower - 0.2, lower + 0.2}).pop_ratio, 2.0);
}

// A trigger interrupts the walk beneath a check-watch with a peer (issue 15's upward
// resumption, script/layer_handback.h): the check-watch lies on the peer from then on and gives it
// the head over the peer's transition in, keeping the arm; the frames before the trigger stay.
TEST(SceneTriggers, AnInterruptBeneathALayerHandsTheLayersGroupsItNeedsToTheNewAction) {
  const char* text = R"(version = 1
[[actor]]
name = "walker"
  [[actor.action]]
  id = "walk"
  model = "walk"
  path = [[0, 4]]
  [[actor.action]]
  model = "check-watch"
  layered = true
  start = "goal:1.2"
  groups = "Left_Arm,Head_Neck,Torso:blend:0.5"
[[trigger]]
name = "look"
  [[trigger.when]]
  kind = "time"
  at = 1.4
  [[trigger.do]]
  kind = "start-action"
  actor = "walker"
  mode = "interrupt"
  action = {id = "notice", model = "peer", target = [1.5, 1.6, 3]}
)";
  const SceneModel scene = parse_scene(text, "t.toml", {.styles_dir = kStyles});
  motion::StyleLibrary styles{kStyles, humanoid()};
  SceneState state = prepare_state(scene);
  run_scene(scene, styles, state, {});
  const auto before = state.actors[0].director.final_cut->clip;
  run_triggers(scene, styles, state, {});
  const ActorRun& run = state.actors[0];
  EXPECT_EQ(run.action_ids, (std::vector<std::string>{"walk", "notice"}));
  expect_same_prefix(*before, *run.director.final_cut->clip, 42);
  ASSERT_EQ(run.director.layers.size(), 1u);
  const script::PlacedLayer& l = run.director.layers[0];
  EXPECT_EQ(l.under, 1);
  ASSERT_EQ(l.handbacks.size(), 1u);
  EXPECT_EQ(l.handbacks[0].groups, group_bit(humanoid().group_index("Head_Neck")));
  const quality::ActorMeasureInputs in = quality::actor_measure_inputs(
      run.script.actor, run.director.performance, *run.director.final_cut);
  const quality::Metrics m = quality::measure_motion(in.motion, in.plants, in.goals);
  bool gaze = false;
  for (const quality::GoalResult& g : m.goals) {
    if (g.name != "2.gaze") continue;
    gaze = true;
    EXPECT_TRUE(g.met) << g.error;
  }
  EXPECT_TRUE(gaze);
  EXPECT_LT(m.skate_mm, 1.0);
  const quality::ActorMeasureInputs at = quality::slice_measure_inputs(in, {1.2, 1.6});
  EXPECT_LT(quality::measure_motion(at.motion, at.plants, at.goals).pop_ratio, 2.0);
}

TEST(SceneTriggers, KeyTimesAreReachedOnceAndNotPastTheirWindow) {
  Loop l;
  // bob's check-watch: every key-time once over the whole run, in order.
  std::vector<std::string> names;
  for (int f = 0; f <= 300; ++f)
    for (const KeyTimeFact& k :
         key_time_facts(l.scene, l.state, f == 0 ? -1.0 : (f - 1) / 30.0, f / 30.0))
      if (k.actor == "bob") names.push_back(k.key_time);
  std::vector<std::string> expected;
  for (const KeyTime& k : l.state.actors[1].director.performance.actions[0].output.key_times)
    expected.push_back(k.name);
  EXPECT_EQ(names, expected);
  // After hero's interrupt at 1.0 s, the reach's key-times after 1.0 s are never reached.
  l.run();
  const script::PerformedAction& grab = l.state.actors[0].director.performance.actions[0];
  const std::vector<KeyTimeFact> late = key_time_facts(l.scene, l.state, 1.0, 100.0);
  for (const KeyTimeFact& k : late) EXPECT_FALSE(k.actor == "hero" && k.action == "grab");
  EXPECT_GT(grab.output.key_times.back().seconds, 1.0);  // there were some to cut
}

TEST(SceneTriggers, AHandEnteringARegionFiresOnItsFirstFrameInside) {
  // hero's left wrist comes within 0.15 m of the reach's target: bob peers at it.
  std::string text = kScene;
  text += R"([[trigger]]
name = "near"
  [[trigger.when]]
  kind = "enter-region"
  entity = "hero.L_Hand"
  min = [0.1, 0.95, 0.2]
  max = [0.5, 1.35, 0.6]
  [[trigger.do]]
  kind = "start-action"
  actor = "bob"
  mode = "interrupt"
  action = {id = "see", model = "peer", target = "hero.L_Hand.palm"}
)";
  const SceneModel scene = parse_text(text, "t.toml");
  motion::StyleLibrary styles{kStyles, humanoid()};
  SceneState state = prepare_state(scene);
  run_scene(scene, styles, state, {});
  // The first frame the wrist is inside, from the final-cut as directed.
  const CharacterModel& m = humanoid();
  const int wrist = m.find_bodypart("L_Hand");
  int first = -1;
  for (int f = 0; f < 90 && first < 0; ++f) {
    const Vec3 p = world_point(m, actor_pose(scene, state, 0, f / 30.0), wrist, Vec3(0.0));
    if (p.x >= 0.1 && p.x <= 0.5 && p.y >= 0.95 && p.y <= 1.35 && p.z >= 0.2 && p.z <= 0.6)
      first = f;
  }
  ASSERT_GT(first, 0);  // outside at first: an edge to rise
  const script::PerformedAction& watch = state.actors[1].director.performance.actions[0];
  ASSERT_LT(first / 30.0, script::transition_start(watch, 0.0, 30.0));
  const FrameFacts facts = kinematic_facts(scene, state, first / 30.0, 1 / 30.0);
  ASSERT_EQ(facts.entities.size(), 1u);
  EXPECT_EQ(facts.entities[0].name, "hero.L_Hand");
  EXPECT_GT(facts.entities[0].speed, 0.01);  // still moving as it arrives
  const TriggerLog log = run_triggers(scene, styles, state, {});
  int near = 0;
  for (const FiredTrigger& f : log.fired) {
    if (f.name != "near") continue;
    ++near;
    EXPECT_EQ(f.time, first / 30.0);
  }
  EXPECT_EQ(near, 1);
  // bob's watch, interrupted before it is lowered, never reaches its release-goal: watch-done
  // does not fire.
  EXPECT_EQ(log.fired.size(), 2u);  // look-up and near
  EXPECT_EQ(state.actors[1].action_ids, (std::vector<std::string>{"watch", "see"}));
}

TEST(SceneTriggers, AnEditThatCannotBeMadeNamesItsTrigger) {
  std::string text = kScene;
  text += R"([[trigger]]
name = "too-late"
  [[trigger.when]]
  kind = "time"
  at = 0.5
  [[trigger.do]]
  kind = "set-parameter"
  actor = "hero"
  action = "grab"
  parameter = "hold-duration"
  value = 0.5
)";
  const SceneModel scene = parse_text(text, "t.toml");
  motion::StyleLibrary styles{kStyles, humanoid()};
  SceneState state = prepare_state(scene);
  run_scene(scene, styles, state, {});
  const std::vector<FiredTrigger> fired = {{2, "too-late", 0.5, scene.triggers[2].actions}};
  try {
    apply_trigger_actions(scene, fired, 0.5, styles, state, {});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "trigger 'too-late' at 0.5 s, actor 'hero': set-parameter: action 'grab' of 'hero' "
              "began at 0 s, not after 0.5 s");
  }
}

}  // namespace
}  // namespace shaker::scene
