// foot-shuffle through the whole pipeline: validation findings one invalid input at a time, then
// displacements over the disc of 0.5 m in eight directions and turns of -60..60 degrees in every
// style, measured by the quality metrics and by where the actor ends up (the final-cut's last
// pose, and the next action's start read from the rough-cut), the feet stepping rather than
// sliding, the range policies, a style swap, a segued action starting from the new place, and
// determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "ik/position_constraints.h"
#include "ik/solver.h"
#include "quality/action_metrics.h"
#include "script/actor.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::motion {
namespace {

StyleLibrary& library() {
  static StyleLibrary styles(std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid());
  return styles;
}

ParameterSetting set(const std::string& model, const std::string& name, const std::string& text) {
  const ParameterDecl* d = find_decl(motion_model_entry(model).parameters, name);
  if (!d) return {name, {}};
  return {name, parse_value(*d, text, humanoid())};
}
ParameterSetting set(const std::string& name, const std::string& text) {
  return set("foot-shuffle", name, text);
}

std::string displacement(double x, double z) { return format_number(x) + ",0," + format_number(z); }

struct Shuffled {
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  script::ActorState state;
  script::FinalCut cut;
  quality::Metrics metrics;
};

Shuffled shuffle(const std::string& style, std::vector<ParameterSetting> settings,
                 const ActorFrame& start = {}) {
  const EmptyWorld world;
  Shuffled r;
  r.actor.start = start;
  script::perform(r.actor, r.state, {"foot-shuffle", style, std::move(settings)}, library(), world);
  r.cut = script::solve_final_cut(r.actor, r.state);
  r.metrics = quality::measure_actor(r.actor, r.state, r.cut);
  return r;
}

double angle_difference_deg(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * kPi)) * kRadToDeg;
}

// The bounds, and the actor standing at `to` at the end: the final-cut's last pose and
// the next action's start (from the rough-cut) within 2 cm and 2 degrees.
void expect_quality(const Shuffled& r, const ActorFrame& to, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(r.metrics.goal_error_mm.has_value());
  EXPECT_LT(*r.metrics.goal_error_mm, 10.0);
  EXPECT_LT(r.metrics.skate_mm, 1.0);
  EXPECT_LT(r.metrics.penetration_mm, 5.0);
  EXPECT_EQ(r.metrics.limit_violations, 0);
  EXPECT_EQ(r.metrics.com_outside_frames, 0);
  EXPECT_LT(r.metrics.pop_ratio, 2.0);
  EXPECT_TRUE(r.cut.engine.unsolved_frames.empty());
  Pose last;
  r.cut.clip->pose(r.cut.clip->interval().end, last);
  for (const ActorFrame& f : {frame_of_pose(last), script::action_start(r.actor, r.state).frame}) {
    EXPECT_LT(glm::length(f.origin - to.origin), 0.02);
    EXPECT_LT(angle_difference_deg(f.facing, to.facing), 2.0);
  }
}

TEST(FootShuffleModel, FindingsOneInvalidInputAtATime) {
  const MotionModelEntry& e = motion_model_entry("foot-shuffle");
  const PreparedStylePtr s = library().load(e, "default");
  const EmptyWorld world;
  const std::unique_ptr<MotionModel> m = e.factory();
  const auto findings = [&](std::vector<ParameterSetting> settings) {
    const script::ActorModel a{"a", &humanoid(), {}, std::nullopt};
    const ActionInputs in{.model = &humanoid(),
                          .style = s.get(),
                          .settings = std::move(settings),
                          .start = script::action_start(a, {}),
                          .world = &world};
    std::string out;
    for (const Finding& f : m->validate(in))
      out += (f.error ? "error: " : "note: ") + f.message + "\n";
    return out;
  };
  EXPECT_EQ(findings({}), "");
  EXPECT_EQ(findings({set("displacement", "0.2,0.1,0.3")}),
            "note: parameter 'displacement' = 0.2,0.1,0.3 is outside its legal range x -0.5..0.5, "
            "y 0..0, z -0.5..0.5 m; clamped to 0.2,0,0.3\n");
  EXPECT_EQ(findings({set("turn", "-75")}),
            "note: parameter 'turn' = -75 is outside its legal range -60..60 deg; clamped to "
            "-60\n");
  EXPECT_EQ(findings({set("displacment", "0.2,0,0")}),
            "error: motion model 'foot-shuffle' has no parameter 'displacment', did you mean "
            "'displacement'?\n");
  EXPECT_EQ(findings({set("turn", "10"), set("turn", "20")}),
            "error: parameter 'turn' is set twice\n");
  EXPECT_THROW(parse_value(*find_decl(e.parameters, "displacement"), "0.2,0", humanoid()), Error);
}

TEST(FootShuffleModel, SweepsTheDiscAndTheTurnsInEveryStyle) {
  const ActorFrame start{{1.0, 0.0, -2.0}, 0.5};  // anywhere: the shuffle is in the actor's frame
  int count = 0;
  for (const std::string& style : library().style_names("foot-shuffle")) {
    std::vector<Vec3> shifts = {Vec3(0.0)};
    for (int k = 0; k < 8; ++k) {
      const double a = k * kPi / 4.0;
      for (double radius : {0.25, 0.5}) {
        shifts.push_back(radius * Vec3(std::sin(a), 0.0, std::cos(a)));
      }
    }
    for (const Vec3& d : shifts) {
      for (double turn : {-60.0, -25.0, 0.0, 40.0, 60.0}) {
        const Shuffled r = shuffle(
            style, {set("displacement", displacement(d.x, d.z)), set("turn", format_number(turn))},
            start);
        const ActorFrame to{start.to_world(d), start.facing + turn * kDegToRad};
        expect_quality(r, to,
                       style + " " + displacement(d.x, d.z) + " turn " + format_number(turn));
        for (const std::string& x : r.state.actions[0].output.reports) ADD_FAILURE() << x;
        ++count;
      }
    }
  }
  EXPECT_EQ(count, 2 * 17 * 5);
}

TEST(FootShuffleModel, TheFeetStepRatherThanSlide) {
  const CharacterModel& m = humanoid();
  // To the left: the left foot leads; to the right, the right (the mirrored lattice).
  for (const char* side : {"0.4,0,0", "-0.4,0,0"}) {
    const Shuffled r = shuffle("default", {set("displacement", side)});
    const bool left = side[0] != '-';
    const Handle& lead = m.handle(left ? "L_Foot.ball" : "R_Foot.ball");
    const Handle& other = m.handle(left ? "R_Foot.ball" : "L_Foot.ball");
    // The first step's foot rises, and lifts off before the other foot does.
    double first_lift[2] = {1e9, 1e9}, highest = 0.0;
    for (int i = 0; i < r.cut.clip->frames().frame_count; ++i) {
      Pose p;
      const double t = r.cut.clip->frame_time(i);
      r.cut.clip->pose(t, p);
      const double y[2] = {handle_position(m, p, lead).y, handle_position(m, p, other).y};
      for (int f = 0; f < 2; ++f) {
        if (y[f] > 0.03 && first_lift[f] > 1e8) first_lift[f] = t;
      }
      highest = std::max(highest, y[0]);
    }
    EXPECT_LT(first_lift[0], first_lift[1]) << side;
    EXPECT_GT(highest, 0.04) << side;
    EXPECT_LT(highest, 0.08) << side;  // a shuffle: the feet barely leave the floor
  }
}

TEST(FootShuffleModel, BeyondTheDiscTheDisplacementIsClampedAndReported) {
  const Shuffled r = shuffle("brisk", {set("displacement", "0.5,0,0.5")});
  const std::vector<std::string>& reports = r.state.actions[0].output.reports;
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0],
            "displacement 0.5,0,0.5 (0.707106781 m) is beyond the 0.5 m style 'brisk' shuffles; "
            "clamped to 0.353553391,0,0.353553391");
  expect_quality(r, {{0.5 / std::sqrt(2.0), 0.0, 0.5 / std::sqrt(2.0)}, 0.0}, "clamped");
}

TEST(FootShuffleModel, AStyleSwapKeepsTheExplicitParameters) {
  const std::vector<ParameterSetting> settings = {set("displacement", "-0.2,0,0.3"),
                                                  set("turn", "-35")};
  std::vector<int> frames;
  for (const std::string& style : library().style_names("foot-shuffle")) {
    const Shuffled r = shuffle(style, settings);
    expect_quality(r, {{-0.2, 0.0, 0.3}, -35.0 * kDegToRad}, style);
    const std::vector<BoundParameter>& p = r.state.actions[0].output.parameters;
    EXPECT_EQ(bound(p, "displacement").value.vector, Vec3(-0.2, 0.0, 0.3));
    EXPECT_EQ(bound(p, "displacement").source, ValueSource::kExplicit);
    EXPECT_EQ(bound(p, "turn").value.number, -35.0);
    frames.push_back(r.cut.clip->frames().frame_count);
  }
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_LT(frames[0], frames[1]);  // brisk is quicker than default
}

TEST(FootShuffleModel, TheNextActionStartsWhereTheShuffleLeftTheActor) {
  const EmptyWorld world;
  Shuffled r;
  script::perform(
      r.actor, r.state,
      {"foot-shuffle", "default", {set("displacement", "0.3,0,-0.2"), set("turn", "50")}},
      library(), world);
  const ActionStart next = script::action_start(r.actor, r.state);
  EXPECT_LT(glm::length(next.frame.origin - Vec3(0.3, 0.0, -0.2)), 0.02);
  EXPECT_LT(angle_difference_deg(next.frame.facing, 50.0 * kDegToRad), 2.0);
  // A peer straight ahead of the new facing: its stance analyser finds the feet where its own
  // base motions stand (no step inserted), and it looks along the new facing.
  script::perform(r.actor, r.state, {"peer", "default", {set("peer", "target", "0,1.7,3")}},
                  library(), world);
  const script::PerformedAction& peer = r.state.actions[1];
  EXPECT_TRUE(peer.output.reports.empty())
      << (peer.output.reports.empty() ? "" : peer.output.reports[0]);
  const Vec3 ahead = next.frame.to_world(Vec3(0.0, 1.7, 3.0));
  EXPECT_LT(glm::length(peer.output.goals[0].target - ahead), 1e-9);
  r.cut = script::solve_final_cut(r.actor, r.state);
  EXPECT_TRUE(r.cut.engine.unsolved_frames.empty());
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
  EXPECT_TRUE(ik::Solver().solve(std::span(&a, 1), c).solved);
  return a.pose;
}

TEST(FootShuffleModel, FromAStaggeredStanceTheStanceAnalyserExtendsTheFirstPlants) {
  const EmptyWorld world;
  Shuffled r;
  r.actor.pose = staggered(0.12);
  script::perform(r.actor, r.state,
                  {"foot-shuffle", "default", {set("displacement", "0,0,0.3"), set("turn", "20")}},
                  library(), world);
  r.cut = script::solve_final_cut(r.actor, r.state);
  r.metrics = quality::measure_actor(r.actor, r.state, r.cut);
  EXPECT_EQ(r.state.actions[0].output.reports,
            std::vector<std::string>{"L_Foot: first plant extended to where the foot stands"});
  // The left foot stays where it stood until it lifts, and the shuffle still ends in place.
  const Handle& ball = humanoid().handle("L_Foot.ball");
  const Vec3 stood = handle_position(humanoid(), *r.actor.pose, ball);
  Pose p;
  r.cut.clip->pose(r.state.actions[0].output.key_times[1].seconds, p);
  EXPECT_LT(glm::length(handle_position(humanoid(), p, ball) - stood), 1e-3);
  // The root starts over the staggered stance: the frame is the stance's, and the shuffle is
  // relative to it.
  const ActorFrame from = r.state.actions[0].start.frame;
  expect_quality(r, {from.to_world({0.0, 0.0, 0.3}), from.facing + 20.0 * kDegToRad}, "staggered");
}

TEST(FootShuffleModel, TwoShufflesInARowCompose) {
  const EmptyWorld world;
  Shuffled r;
  const std::vector<ParameterSetting> step = {set("displacement", "0.3,0,0.2"), set("turn", "-40")};
  script::perform(r.actor, r.state, {"foot-shuffle", "brisk", step}, library(), world);
  script::perform(r.actor, r.state, {"foot-shuffle", "default", step}, library(), world);
  // The second finds the feet where its base motions stand: nothing to fit.
  EXPECT_TRUE(r.state.actions[1].output.reports.empty());
  r.cut = script::solve_final_cut(r.actor, r.state);
  EXPECT_TRUE(r.cut.engine.unsolved_frames.empty());
  const ActorFrame once{{0.3, 0.0, 0.2}, -40.0 * kDegToRad};
  const ActorFrame twice{once.to_world({0.3, 0.0, 0.2}), 2.0 * once.facing};
  Pose last;
  r.cut.clip->pose(r.cut.clip->interval().end, last);
  EXPECT_LT(glm::length(frame_of_pose(last).origin - twice.origin), 0.02);
  EXPECT_LT(angle_difference_deg(frame_of_pose(last).facing, twice.facing), 2.0);
  // Across the boundary each foot stays where the first shuffle put it until the second lifts
  // it. (The quality metrics of the two together wait for the segues: a plant ending at the
  // first action's last frame and the next one starting there overlap by that frame.)
  const CharacterModel& m = humanoid();
  const double boundary = r.state.actions[0].interval.end;
  const double lift = r.state.actions[1].output.key_times[1].seconds;
  Pose at_boundary;
  r.cut.clip->pose(boundary, at_boundary);
  for (const char* h : {"L_Foot.ball", "L_Foot.heel", "R_Foot.ball", "R_Foot.heel"}) {
    const Vec3 placed = handle_position(m, at_boundary, m.handle(h));
    for (double t = boundary - 0.1; t <= lift; t += 1.0 / 30.0) {
      Pose p;
      r.cut.clip->pose(t, p);
      EXPECT_LT(glm::length(handle_position(m, p, m.handle(h)) - placed), 1e-3) << h << " " << t;
    }
  }
}

TEST(FootShuffleModel, DeclaresNoParameterUnderTheScriptsReservedNames) {
  // The segues' transition controls are parameters of the action they lead into (issue 11).
  for (const char* reserved :
       {"transition-duration", "transition-geometry", "transition-resolve", "enter-offset",
        "exit-offset", "pause", "start-position", "start-facing"}) {
    EXPECT_EQ(find_decl(motion_model_entry("foot-shuffle").parameters, reserved), nullptr)
        << reserved;
  }
}

TEST(FootShuffleModel, Deterministic) {
  const std::vector<ParameterSetting> s = {set("displacement", "0.1,0,-0.4"), set("turn", "20")};
  const Shuffled a = shuffle("brisk", s), b = shuffle("brisk", s);
  EXPECT_EQ(a.cut.clip->frames().rotations, b.cut.clip->frames().rotations);
  EXPECT_EQ(a.cut.clip->frames().root, b.cut.clip->frames().root);
}

}  // namespace
}  // namespace shaker::motion
