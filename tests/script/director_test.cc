// The director end to end: segued actions with their transitions — durations, geometries,
// footsteps across them, pauses, dependent parameters — measured by the quality metrics; the
// stages' caching observed by counting what ran; the same script twice gives the same bytes.
#include "script/director.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "director_fixture.h"
#include "ik/mass_speed.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::script::test {
namespace {

constexpr const char* kWatchThenReach[] = {"check-watch", "reach target=0.3,1.25,0.45"};

void expect_quality(const quality::Metrics& m, const std::string& what, double pop = 2.0) {
  if (m.goal_error_mm) {
    EXPECT_LT(*m.goal_error_mm, 10.0) << what;
  }
  if (m.goal_error_deg) {
    EXPECT_LT(*m.goal_error_deg, 3.0) << what;
  }
  EXPECT_LT(m.skate_mm, 1.0) << what;
  EXPECT_LT(m.penetration_mm, 5.0) << what;
  EXPECT_EQ(m.limit_violations, 0) << what;
  EXPECT_LT(m.pop_ratio, pop) << what << " at " << m.pop.handle << " frame " << m.pop.frame;
  EXPECT_EQ(m.com_outside_frames, 0) << what;
}

// The metrics over 0.2 s either side of each transition's start and end.
void expect_smooth_boundaries(const Directed& d, const std::string& what) {
  for (size_t i = 1; i < d.state.transitions.size(); ++i) {
    const TimeInterval t = d.state.transitions[i]->interval;
    for (double at : {t.start, t.end}) {
      const quality::ActorMeasureInputs part =
          quality::slice_measure_inputs(d.inputs, {at - 0.2, at + 0.2});
      const quality::Metrics m = quality::measure_motion(part.motion, part.plants, part.goals);
      EXPECT_LT(m.pop_ratio, 2.0) << what << ": transition " << i << " at " << at << " s, "
                                  << m.pop.handle;
    }
  }
}

Vec3 handle_at(const Directed& d, const std::string& handle, double t) {
  Pose p;
  d.state.final_cut->clip->pose(t, p);
  const Handle& h = humanoid().handle(handle);
  return world_point(humanoid(), p, h.bodypart, h.point);
}

TEST(Director, ASeguedActionStartsWhereItsPredecessorsReleaseLeavesTheActor) {
  const Directed d = direct_script({kWatchThenReach[0], kWatchThenReach[1]});
  ASSERT_EQ(d.state.performance.actions.size(), 2u);
  const PerformedAction& watch = d.state.performance.actions[0];
  const PerformedAction& reach = d.state.performance.actions[1];
  // check-watch's exit is its release-goal `lower` (canonical 3); the reach starts there.
  const double lower = canonical_to_seconds(watch.output.key_times, 3.0);
  EXPECT_DOUBLE_EQ(reach.start.time, lower);
  EXPECT_DOUBLE_EQ(watch.window.end, lower);
  EXPECT_DOUBLE_EQ(reach.window.start, lower);
  // The transition ends at the reach's achieve-goal (touch, canonical 1).
  const TransitionRecord& t = *d.state.transitions[1];
  EXPECT_DOUBLE_EQ(t.interval.start, lower);
  EXPECT_NEAR(t.interval.end, reach.output.key_times[1].seconds, 1e-9);
  expect_quality(d.metrics, "check-watch then reach");
  expect_smooth_boundaries(d, "check-watch then reach");
}

TEST(Director, FromTheHeldWatchTheHandGoesStraightToTheReachUnderHermite) {
  Script s = script_of({kWatchThenReach[0], kWatchThenReach[1]});
  s.actions[1].transition.geometry = TransitionGeometry::kPoseToPose;
  const Directed d = direct_script(s);
  const TimeInterval t = d.state.transitions[1]->interval;
  const Vec3 goal = d.state.performance.actions[1].output.goals[0].target;
  // The watch hand (left) never turns back towards the rest pose on its way: its distance to the
  // reach goal falls frame after frame.
  double last = 1e9;
  for (double u = t.start; u <= t.end + 1e-9; u += 1.0 / 30.0) {
    const double dist = glm::length(handle_at(d, "L_Hand.palm", u) - goal);
    EXPECT_LT(dist, last + 0.002) << u;
    last = std::min(last, dist);
  }
  EXPECT_LT(last, 0.01);
}

TEST(Director, EveryGeometryMethodOnWatchThenReachMeetsTheQualityBounds) {
  for (const char* geometry : {"pose-to-pose", "blend", "warp", "best", "warp-named:Left_Arm"}) {
    const Directed d = direct_script(
        {kWatchThenReach[0], std::string(kWatchThenReach[1]) + " transition-geometry=" + geometry});
    expect_quality(d.metrics, geometry);
  }
}

TEST(Director, ExplicitDurationsAreHonoured) {
  for (const char* seconds : {"0.5", "0.9", "1.5"}) {
    const Directed d = direct_script(
        {kWatchThenReach[0], std::string(kWatchThenReach[1]) + " transition-duration=" + seconds});
    EXPECT_NEAR(d.state.transitions[1]->interval.duration(), std::stod(seconds), 1e-9) << seconds;
    EXPECT_LT(*d.metrics.goal_error_mm, 10.0);
  }
}

TEST(Director, FastAsPossibleNeverExceedsTheMassSpeedLimits) {
  for (const char* resolve : {"mean", "fastest-legal"}) {
    const Directed d =
        direct_script({kWatchThenReach[0], std::string(kWatchThenReach[1]) +
                                               " transition-duration=fast-as-possible "
                                               "transition-resolve=" +
                                               resolve});
    const TimeInterval t = d.state.transitions[1]->interval;
    const std::vector<double> limits = motion::mass_speed_limits(humanoid());
    std::vector<double> speed(humanoid().group_count());
    for (double u = t.start; u < t.end - 1e-9; u += 1.0 / 30.0) {
      ik::mass_speed(*d.state.transitions[1]->clip, u, 1.0 / 30.0, speed);
      for (int g = 0; g < humanoid().group_count(); ++g)
        EXPECT_LE(speed[g], limits[g] * (1.0 + 1e-9)) << humanoid().group_name(g) << " " << u;
    }
    // ... and it is faster than the proportional default.
    const Directed p = direct_script({kWatchThenReach[0], kWatchThenReach[1]});
    EXPECT_LT(t.duration(), p.state.transitions[1]->interval.duration()) << resolve;
  }
}

TEST(Director, APauseHoldsThePoseAndShiftsWhatComesAfter) {
  const Directed plain = direct_script(std::vector<std::string>{"check-watch"});
  const Directed paused = direct_script(std::vector<std::string>{"check-watch pause=2.5:0.6"});
  const PerformedAction& a = plain.state.performance.actions[0];
  const PerformedAction& b = paused.state.performance.actions[0];
  EXPECT_NEAR(b.interval.end - a.interval.end, 0.6, 1e-9);
  // Key-times after the pause (lower, end) are 0.6 s later; those before it are not.
  EXPECT_DOUBLE_EQ(b.output.key_times[2].seconds, a.output.key_times[2].seconds);
  EXPECT_NEAR(b.output.key_times[3].seconds - a.output.key_times[3].seconds, 0.6, 1e-9);
  // The pose holds over the pause (the gaze invariant holds it in the final-cut too).
  const double at = motion::ActionClock{a.output.key_times, {}}.seconds(2.5);
  const Vec3 hand = handle_at(paused, "L_Hand.palm", at);
  for (double u = at; u <= at + 0.6 + 1e-9; u += 0.1)
    EXPECT_LT(glm::length(handle_at(paused, "L_Hand.palm", u) - hand), 1e-3) << u;
  // The gaze invariant (look to lower) lasts 0.6 s longer.
  double plain_gaze = 0.0, paused_gaze = 0.0;
  for (const ik::TimedConstraint& c : plain.state.final_cut->constraints)
    plain_gaze = std::max(plain_gaze, c.active.end - c.active.start);
  for (const ik::TimedConstraint& c : paused.state.final_cut->constraints)
    paused_gaze = std::max(paused_gaze, c.active.end - c.active.start);
  EXPECT_NEAR(paused_gaze - plain_gaze, 0.6, 1e-9);
  expect_quality(paused.metrics, "paused check-watch");
}

TEST(Director, AChangedParameterReExecutesOnlyWhatDependsOnIt) {
  Script s = script_of({"reach target=0.3,1.2,0.4", "check-watch", "reach target=-0.3,1.1,0.4"});
  const motion::EmptyWorld world;
  DirectorState state;
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 3);
  EXPECT_EQ(state.stats.placed, 3);
  EXPECT_EQ(state.stats.solved, 1);
  direct(s, library(), world, state);  // nothing changed
  EXPECT_EQ(state.stats.executed, 0);
  EXPECT_EQ(state.stats.placed, 0);
  EXPECT_EQ(state.stats.solved, 0);
  s.actions[2] = action(s, "reach target=-0.35,1.1,0.4");  // the last action only
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 1);
  EXPECT_EQ(state.stats.placed, 1);
  EXPECT_EQ(state.stats.solved, 1);
  s.actions[1].transition.seconds = 0.7;  // a transition: placed anew, executed again after it
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 1);
  EXPECT_EQ(state.stats.placed, 2);
  // The cheap path: a changed invariant value re-runs only the clean-up.
  const std::vector<motion::ActionInvariant>& invariants =
      state.performance.actions[0].output.invariants;
  const auto found = std::find_if(invariants.begin(), invariants.end(),
                                  [](const auto& i) { return i.name == "L_Hand.palm on target"; });
  ASSERT_NE(found, invariants.end());
  const motion::ActionInvariant contact = *found;
  set_invariant_point(state, 0, contact.name, contact.point + Vec3(0.0, 0.02, 0.0));
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 0);
  EXPECT_EQ(state.stats.placed, 0);
  EXPECT_EQ(state.stats.solved, 1);
  const Handle& palm = humanoid().handle("L_Hand.palm");
  Pose p;
  const double touch = state.performance.actions[0].output.key_times[1].seconds;
  state.final_cut->clip->pose(touch, p);
  // The palm is on the moved point now.
  EXPECT_LT(glm::length(world_point(humanoid(), p, palm.bodypart, palm.point) -
                        (contact.point + Vec3(0.0, 0.02, 0.0))),
            0.002);
  EXPECT_THROW(set_invariant_point(state, 0, "no such", Vec3(0.0)), Error);
  EXPECT_THROW(set_invariant_point(state, 7, contact.name, Vec3(0.0)), Error);
}

TEST(Director, TheSameScriptTwiceGivesIdenticalBytes) {
  const std::vector<std::string> words = {"reach target=0.3,1.2,0.4", "check-watch pause=2.5:0.3",
                                          "reach target=-0.3,1.0,0.4 transition-geometry=blend"};
  const Directed a = direct_script(words), b = direct_script(words);
  ASSERT_EQ(a.inputs.motion.poses.size(), b.inputs.motion.poses.size());
  for (size_t f = 0; f < a.inputs.motion.poses.size(); ++f) {
    EXPECT_EQ(std::memcmp(&a.inputs.motion.poses[f], &b.inputs.motion.poses[f], sizeof(Pose)), 0)
        << f;
  }
}

TEST(Director, TheStartOfASeguedActionIsItsPredecessorsToSet) {
  Script s = script_of({"reach start-position=1,0,2 start-facing=90"});
  EXPECT_EQ(s.actor.start.origin, Vec3(1.0, 0.0, 2.0));
  EXPECT_NEAR(s.actor.start.facing, kPi / 2.0, 1e-12);
  try {
    s.actions.push_back(action(s, "check-watch start-facing=30"));
    FAIL() << "accepted a start on a segued action";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "parameter 'start-facing' of action 2 ('check-watch') is where its predecessor "
              "left the actor; only the first action of the chain, 'reach' (action 1), sets it");
  }
}

TEST(Director, BadScriptParametersNameTheLegalValues) {
  Script s = script_of({"reach"});
  const auto message = [&](const std::string& words) {
    try {
      action(s, words);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("check-watch transition-duration=slow"),
            "parameter 'transition-duration': expected constant|fast-as-possible|proportional|"
            "SECONDS, found 'slow'");
  EXPECT_EQ(message("check-watch transition-duration=99"),
            "parameter 'transition-duration': expected seconds in 0.001..10, found '99'");
  EXPECT_EQ(message("check-watch transition-geometry=blnd"),
            "parameter 'transition-geometry': expected blend|pose-to-pose|warp|best|warp-named, "
            "found 'blnd', did you mean 'blend'?");
  EXPECT_EQ(message("check-watch transition-geometry=warp-named"),
            "parameter 'transition-geometry': warp-named needs its groups "
            "(warp-named:GROUP+GROUP)");
  EXPECT_EQ(message("check-watch transition-geometry=warp-named:Left_Arm+"),
            "parameter 'transition-geometry': expected warp-named:GROUP+GROUP, found "
            "'warp-named:Left_Arm+'");
  EXPECT_EQ(message("check-watch transition-resolve=fastest"),
            "parameter 'transition-resolve': expected mean|fastest-legal, found 'fastest'");
  EXPECT_EQ(message("check-watch enter-offset=x"),
            "parameter 'enter-offset': expected seconds in -10..10, found 'x'");
  EXPECT_EQ(message("check-watch pause=2"),
            "parameter 'pause': expected C:S (canonical time C >= 0, S seconds in 0..60), found "
            "'2'");
  EXPECT_EQ(message("check-watch pause=2:0"),
            "parameter 'pause': expected C:S (canonical time C >= 0, S seconds in 0..60), found "
            "'2:0'");
  // A warp-named group the model lacks, a pause outside the action, an exit offset that starts
  // the transition outside the predecessor: named with the action at fault.
  const auto direct_message = [&](const std::vector<std::string>& words) {
    try {
      direct_script(words);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(direct_message({"reach", "check-watch transition-geometry=warp-named:Left_Am"}),
            "action 2 ('check-watch'): warp-named: no bodypart-group 'Left_Am', did you mean "
            "'Left_Arm'?");
  EXPECT_EQ(direct_message(std::vector<std::string>{"check-watch pause=9:1"}),
            "action 1 ('check-watch'): pause at canonical time 9: expected 0..4");
  EXPECT_EQ(direct_message({"reach", "check-watch pause=0.5:1"}),
            "action 2 ('check-watch'): pause at canonical time 0.5: expected 2..4 (after the "
            "transition into the action)");
  EXPECT_NE(direct_message({"reach", "check-watch exit-offset=-9"})
                .find("action 2 ('check-watch'): the transition into it would begin at"),
            std::string::npos);
}

}  // namespace
}  // namespace shaker::script::test

namespace shaker::script::test {
namespace {

// Ten actions of all four models, each transition with the model's and style's own methods.
const std::vector<std::string> kTenActions = {
    "reach target=0.3,1.2,0.45 hold-duration=0.6",
    "foot-shuffle displacement=0.3,0,0.2 turn=20",
    "peer target=-1,1.6,2",
    "check-watch hold-duration=0.8",
    "foot-shuffle displacement=-0.2,0,-0.3 turn=-30",
    "reach target=-0.35,1.0,0.4",
    "peer target=1.5,1.2,1.5 hold-duration=0.5",
    "check-watch hand=right",
    "foot-shuffle displacement=0,0,0.4",
    "reach target=0.25,1.1,0.35",
};

TEST(Director, AStanceChangeBetweenActionsStepsWithoutSliding) {
  // The reach leaves the feet where its lattice put them; check-watch's base motion stands
  // parallel: the stance analyser inserts a step for each foot inside the transition, and the
  // feet never slide. Mid-step the pop ratio reaches 2.2 (the clean-up's per-frame pass moving
  // the root under a just-released foot); the transition boundaries stay under 2.
  const Directed d = direct_script(
      {"reach target=0.3,1.2,0.45 hold-duration=0.6", "check-watch hold-duration=0.8"});
  const std::vector<std::string>& notes = d.state.performance.actions[1].output.reports;
  EXPECT_NE(
      std::find(notes.begin(), notes.end(), "L_Foot: step inserted from where the foot stands"),
      notes.end());
  EXPECT_GE(d.state.transitions[1]->steps_seconds, 0.4);
  expect_quality(d.metrics, "reach then check-watch", 2.5);
  expect_smooth_boundaries(d, "reach then check-watch");
}

TEST(Director, AGazeAtAWorldPointEndsWithoutAPop) {
  // The peer's gaze turns neck, torso and root in the clean-up; where it ends (the transition
  // into the reach) that correction eases out with the keys instead of dropping (5.0 before).
  for (const char* geometry : {"best", "blend", "pose-to-pose"}) {
    const Directed d =
        direct_script({"peer target=1,1.6,2", std::string("reach target=-0.3,1.1,0.4 "
                                                          "transition-geometry=") +
                                                  geometry});
    expect_quality(d.metrics, std::string("peer then reach, ") + geometry);
    expect_smooth_boundaries(d, std::string("peer then reach, ") + geometry);
  }
}

TEST(Director, TenSeguedActionsMeetEveryGoalWithinTheQualityBounds) {
  const Directed d = direct_script(kTenActions);
  ASSERT_EQ(d.state.performance.actions.size(), 10u);
  for (const quality::GoalResult& g : d.metrics.goals)
    EXPECT_TRUE(g.met) << g.name << " " << g.error;
  size_t goals = 0;
  for (const PerformedAction& a : d.state.performance.actions) goals += a.output.goals.size();
  EXPECT_EQ(d.metrics.goals.size(), goals);
  EXPECT_GE(goals, 10u);  // every action promises at least one
  expect_quality(d.metrics, "ten actions");
  expect_smooth_boundaries(d, "ten actions");
  for (size_t i = 1; i < d.state.performance.actions.size(); ++i) {
    const PerformedAction& a = d.state.performance.actions[i];
    const quality::ActorMeasureInputs part = quality::slice_measure_inputs(d.inputs, a.window);
    expect_quality(quality::measure_motion(part.motion, part.plants, part.goals),
                   "action " + std::to_string(i + 1));
  }
}

TEST(Script, NoMotionModelDeclaresAReservedParameterName) {
  for (const motion::MotionModelEntry& e : motion::motion_models()) {
    for (const motion::ParameterDecl& d : e.parameters)
      EXPECT_FALSE(is_reserved_parameter(d.name)) << e.name << " declares " << d.name;
  }
  EXPECT_TRUE(is_reserved_parameter("pause"));
  EXPECT_FALSE(is_reserved_parameter("target"));
}

}  // namespace
}  // namespace shaker::script::test
