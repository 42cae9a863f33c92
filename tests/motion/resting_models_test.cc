// The resting models: motionless (hold the current pose, the feet where they stand) and rest (to
// the rest stance where the feet stand). Invalid inputs one at a time; each swept over its
// parameters alone and after the models that leave the actor elsewhere (a shuffle, a reach, a
// check-watch), held to the quality bounds; motionless moves nothing, rest ends in the rest pose.
#include <gtest/gtest.h>

#include "../script/director_fixture.h"
#include "ik/position_constraints.h"
#include "ik/solver.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::script::test {
namespace {

motion::ParameterSetting set(const std::string& model, const std::string& name,
                             const std::string& text) {
  const motion::ParameterDecl* d =
      motion::find_decl(motion::motion_model_entry(model).parameters, name);
  if (!d) return {name, {}};
  return {name, motion::parse_value(*d, text, humanoid())};
}

std::string findings(const std::string& model, std::vector<motion::ParameterSetting> settings) {
  const motion::MotionModelEntry& e = motion::motion_model_entry(model);
  const motion::PreparedStylePtr style = library().load(e, "default");
  const motion::EmptyWorld world;
  ActorModel a{"a", &humanoid(), {}, std::nullopt};
  const motion::ActionInputs in{.model = &humanoid(),
                                .style = style.get(),
                                .settings = std::move(settings),
                                .start = action_start(a, {}),
                                .world = &world};
  std::string s;
  for (const motion::Finding& x : e.factory()->validate(in))
    s += (x.error ? "error: " : "note: ") + x.message + "\n";
  return s;
}

TEST(RestingModels, FindingsOneInvalidInputAtATime) {
  EXPECT_EQ(findings("motionless", {}), "");
  EXPECT_EQ(findings("rest", {}), "");
  EXPECT_EQ(findings("motionless", {set("motionless", "durtion", "1")}),
            "error: motion model 'motionless' has no parameter 'durtion', did you mean "
            "'duration'?\n");
  EXPECT_EQ(findings("motionless", {set("motionless", "duration", "700")}),
            "note: parameter 'duration' = 700 is outside its legal range 0..600 s; clamped to "
            "600\n");
  EXPECT_EQ(findings("rest", {set("rest", "duration", "0.01")}),
            "note: parameter 'duration' = 0.01 is outside its legal range 0.1..10 s; clamped to "
            "0.1\n");
  EXPECT_EQ(
      findings("rest", {set("rest", "hold-duration", "1"), set("rest", "hold-duration", "2")}),
      "error: parameter 'hold-duration' is set twice\n");
  EXPECT_EQ(findings("rest", {set("rest", "hand", "left")}),
            "error: motion model 'rest' has no parameter 'hand'\n");
  EXPECT_THROW(
      motion::parse_value(
          *motion::find_decl(motion::motion_model_entry("motionless").parameters, "duration"),
          "forever", humanoid()),
      Error);
}

void expect_quality(const quality::Metrics& m, const std::string& what) {
  for (const quality::GoalResult& g : m.goals)
    EXPECT_TRUE(g.met) << what << ": " << g.name << " " << g.error;
  EXPECT_LT(m.skate_mm, 1.0) << what;
  EXPECT_LT(m.penetration_mm, 5.0) << what;
  EXPECT_EQ(m.limit_violations, 0) << what;
  EXPECT_LT(m.pop_ratio, 2.0) << what << " at " << m.pop.handle << " frame " << m.pop.frame;
  EXPECT_EQ(m.com_outside_frames, 0) << what;
}

// The largest distance any handle of the model travels from where it is at `from`, over
// [from, to] of the final-cut, in mm.
double handle_travel_mm(const Directed& d, double from, double to) {
  const CharacterModel& m = humanoid();
  Pose p;
  d.state.final_cut->clip->pose(from, p);
  std::vector<Vec3> first;
  for (const Handle& h : m.handles()) first.push_back(handle_position(m, p, h));
  double worst = 0.0;
  for (double t = from; t <= to + 1e-9; t += 1.0 / 30.0) {
    d.state.final_cut->clip->pose(t, p);
    for (size_t h = 0; h < first.size(); ++h)
      worst = std::max(worst, glm::length(handle_position(m, p, m.handles()[h]) - first[h]));
  }
  return worst * 1e3;
}

TEST(RestingModels, MotionlessHoldsForItsDurationMovingNothing) {
  for (const char* duration : {"0", "0.5", "1", "3", "10"}) {
    const Directed d =
        direct_script(std::vector<std::string>{std::string("motionless duration=") + duration});
    const PerformedAction& a = d.state.performance.actions[0];
    const std::vector<KeyTime>& k = a.output.key_times;
    EXPECT_NEAR(k[2].seconds - k[1].seconds, std::max(std::stod(duration), 1.0 / 30.0), 1e-9);
    EXPECT_EQ(handle_travel_mm(d, a.interval.start, a.interval.end), 0.0) << duration;
    expect_quality(d.metrics, duration);
  }
}

TEST(RestingModels, MotionlessAfterAShuffleKeepsTheFeetWhereTheShuffleLeftThem) {
  const CharacterModel& m = humanoid();
  const std::pair<const char*, const char*> shuffles[] = {
      {"foot-shuffle", "default"},
      {"foot-shuffle displacement=0.3,0,0.2 turn=30", "default"},
      {"foot-shuffle displacement=-0.4,0,-0.1 turn=-45", "default"},
      {"foot-shuffle displacement=0,0,0.4", "brisk"}};
  for (const auto& [shuffle, style] : shuffles) {
    SCOPED_TRACE(std::string(shuffle) + " " + style);
    Script s = script_of({});
    add_action(s, action_words(shuffle, style));
    add_action(s, action_words("motionless duration=1.5"));
    const Directed d = direct_script(s);
    const PerformedAction& still = d.state.performance.actions[1];
    const double from = still.output.key_times[1].seconds, to = still.interval.end;
    EXPECT_LT(handle_travel_mm(d, from, to), 0.01);
    // Each ball where the shuffle placed it (its goal's target), within a millimetre, held.
    for (const motion::ActionGoal& g : d.state.performance.actions[0].output.goals) {
      Pose p;
      d.state.final_cut->clip->pose(to, p);
      EXPECT_LT(glm::length(handle_position(m, p, m.handle(g.handle.handle)) - g.target), 1e-3)
          << g.name;
    }
    expect_quality(d.metrics, shuffle);
  }
}

TEST(RestingModels, MotionlessHoldsWhateverPoseTheActionBeforeLeft) {
  for (const char* before : {"reach target=0.3,1.25,0.45", "reach target=-0.4,0.3,0.5",
                             "check-watch", "peer target=-1,1.6,2", "head-shake"}) {
    SCOPED_TRACE(before);
    const Directed d = direct_script({before, "motionless duration=1"});
    const PerformedAction& still = d.state.performance.actions[1];
    EXPECT_LT(handle_travel_mm(d, still.output.key_times[1].seconds, still.interval.end), 0.01);
    expect_quality(d.metrics, before);
  }
}

// The largest angle of any joint but the root from its rest rotation, degrees.
double from_rest_deg(const Pose& p) {
  const CharacterModel& m = humanoid();
  double worst = 0.0;
  for (int b = 1; b < m.bodypart_count(); ++b) {
    const double w = std::min(1.0, std::abs(double(p.rotations[size_t(b)].w)));
    worst = std::max(worst, 2.0 * std::acos(w) * kRadToDeg);
  }
  return worst;
}

TEST(RestingModels, RestEndsInTheRestPoseFromWhereverTheActorIs) {
  const CharacterModel& m = humanoid();
  const Pose rest = m.rest_pose();
  const double stance = glm::length(handle_position(m, rest, m.handle("L_Foot.ball")) -
                                    handle_position(m, rest, m.handle("R_Foot.ball")));
  for (const char* before :
       {"", "reach target=0.3,1.25,0.45", "reach target=-0.4,0.3,0.5", "reach target=0.6,1.9,0.3",
        "check-watch", "peer target=-1,1.6,2", "foot-shuffle displacement=0.3,0,0.2 turn=30",
        "sigh", "relief-wipe hand=left"}) {
    SCOPED_TRACE(before);
    const Directed d =
        *before ? direct_script({before, "rest"}) : direct_script(std::vector<std::string>{"rest"});
    const PerformedAction& a = d.state.performance.actions.back();
    Pose end;
    d.state.final_cut->clip->pose(a.interval.end, end);
    // Every joint within the solver's straight-limb margin (2.9 degrees, the knees and elbows)
    // of rest, the trunk upright, the feet side by side as at rest.
    EXPECT_LT(from_rest_deg(end), 3.0);
    const Vec3 up = end.rotations[0] * Vec3(0, 1, 0);
    EXPECT_GT(up.y, std::cos(0.5 * kDegToRad));
    const double feet = glm::length(handle_position(m, end, m.handle("L_Foot.ball")) -
                                    handle_position(m, end, m.handle("R_Foot.ball")));
    EXPECT_NEAR(feet, stance, 0.01);
    // Nothing moves after `rest`.
    EXPECT_LT(handle_travel_mm(d, a.output.key_times[1].seconds, a.interval.end), 0.05);
    expect_quality(d.metrics, before);
  }
}

TEST(RestingModels, RestTakesItsDurationOrTheStylesPace) {
  for (const char* duration : {"0.4", "1", "2.5"}) {
    const Directed d =
        direct_script(std::vector<std::string>{std::string("rest duration=") + duration});
    const std::vector<KeyTime>& k = d.state.performance.actions[0].output.key_times;
    EXPECT_NEAR(k[1].seconds - k[0].seconds, std::stod(duration), 1e-9);
  }
  // At the style's pace a pose further from rest takes longer: a reach to the floor more than
  // a glance at the watch; both at least a third of a second.
  auto paced = [](const char* before) {
    const Directed d = direct_script({before, "rest"});
    return d.state.transitions[1]->interval.duration();
  };
  const double low = paced("reach target=-0.4,0.3,0.5"), watch = paced("check-watch");
  EXPECT_GT(low, watch);
  EXPECT_GE(watch, 1.0 / 3.0);
}

// The rest pose with the left foot `forward` metres ahead, both feet flat (IK, root free).
Pose staggered(double forward) {
  const CharacterModel& m = humanoid();
  Pose rest = m.rest_pose();
  std::vector<ik::ConstraintPtr> c;
  for (const char* h : {"L_Foot.ball", "L_Foot.heel", "R_Foot.ball", "R_Foot.heel"}) {
    Vec3 at = handle_position(m, rest, m.handle(h));
    if (h[0] == 'L') at.z += forward;
    c.push_back(std::make_shared<ik::NailConstraint>(ik::actor_point(m, h), at, 0));
  }
  ik::IkActor a{&m, rest, &rest, {}};
  ik::Solver solver;
  EXPECT_TRUE(solver.solve(std::span(&a, 1), c).solved);
  return a.pose;
}

TEST(RestingModels, RestStepsAFootThatIsElsewhere) {
  Script s = script_of({"rest"});
  s.actor.pose = staggered(0.2);
  const Directed d = direct_script(s);
  const motion::MotionModelOutput& out = d.state.performance.actions[0].output;
  ASSERT_FALSE(out.reports.empty());
  EXPECT_EQ(out.reports[0], "L_Foot: step inserted from where the foot stands");
  expect_quality(d.metrics, "staggered");
  // Too short for the step: lengthened, and said so.
  Script quick = script_of({"rest duration=0.1"});
  quick.actor.pose = staggered(0.2);
  const Directed q = direct_script(quick);
  const motion::MotionModelOutput& qo = q.state.performance.actions[0].output;
  ASSERT_FALSE(qo.reports.empty());
  EXPECT_EQ(qo.reports[0],
            "duration 0.1 s is too short for the steps to the rest stance; lengthened to 0.25 s");
  EXPECT_NEAR(qo.key_times[1].seconds - qo.key_times[0].seconds, 0.25, 1.0 / 60.0);
}

}  // namespace
}  // namespace shaker::script::test
