// The table-driven gesture models (motion/gesture_model.h) and their repetition
// (motion/gesture_repeat.h): the repetition's key-times, phases and seams on known inputs; each
// gesture's invalid inputs one at a time; then every gesture swept over its legal timing values
// and sides in every style through the whole pipeline, held to the quality bounds.
#include <gtest/gtest.h>

#include "clip/keyframed_primitive.h"
#include "core/error.h"
#include "motion/gesture_model.h"
#include "motion/gesture_repeat.h"
#include "motion/models/models.h"
#include "quality/action_metrics.h"
#include "script/actor.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::motion {
namespace {

// The gestures of this table (their rows in motion/models/).
const std::vector<std::string>& gestures() {
  static const std::vector<std::string> g = {"ah-ha",      "arms-akimbo", "catch-breath",
                                             "fist-shake", "foot-stomp",  "shrug"};
  return g;
}

StyleLibrary& library() {
  static StyleLibrary l(std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid());
  return l;
}

ParameterSetting set(const std::string& model, const std::string& name, const std::string& text) {
  const ParameterDecl* d = find_decl(motion_model_entry(model).parameters, name);
  if (!d) return {name, {}};
  return {name, parse_value(*d, text, humanoid())};
}

std::string findings(const std::string& model, std::vector<ParameterSetting> settings) {
  const MotionModelEntry& e = motion_model_entry(model);
  const PreparedStylePtr style = library().load(e, "default");
  const EmptyWorld world;
  script::ActorModel a{"a", &humanoid(), {}, std::nullopt};
  const ActionInputs in{.model = &humanoid(),
                        .style = style.get(),
                        .settings = std::move(settings),
                        .start = script::action_start(a, {}),
                        .world = &world};
  std::string s;
  for (const Finding& x : e.factory()->validate(in))
    s += (x.error ? "error: " : "note: ") + x.message + "\n";
  return s;
}

// ---- repetition on known inputs

std::vector<KeyTime> times(std::initializer_list<double> t) {
  std::vector<KeyTime> out;
  int i = 0;
  for (double x : t) out.push_back({"k" + std::to_string(i++), x});
  return out;
}

TEST(GestureRepeat, KeyTimesAfterTheCycleShiftByTheExtraCycles) {
  const std::vector<KeyTime> k = repeated_key_times(times({0, 0.5, 1.1, 2}), {1, 2, 3});
  EXPECT_DOUBLE_EQ(k[0].seconds, 0.0);
  EXPECT_DOUBLE_EQ(k[1].seconds, 0.5);
  EXPECT_DOUBLE_EQ(k[2].seconds, 1.1 + 2 * 0.6);
  EXPECT_DOUBLE_EQ(k[3].seconds, 2.0 + 2 * 0.6);
  EXPECT_THROW(repeated_key_times(times({0, 1}), {1, 1, 2}), Error);
  EXPECT_THROW(repeated_key_times(times({0, 1}), {0, 2, 2}), Error);
  EXPECT_THROW(repeated_key_times(times({0, 1}), {0, 1, 0}), Error);
}

TEST(GestureRepeat, PhasesInsideTheCycleRepeatAtTheirFractionsAndJoinAcrossSeams) {
  // A stomp: flat until 1.25, free to 1.5, flat from 1.5; the cycle is canonical 1..2 (1..2 s).
  const std::vector<KeyTime> k = times({0, 1, 2, 3});
  const std::vector<FootPhase> in = {{7, FootState::kFlat, 0, 1.25},
                                     {7, FootState::kFree, 1.25, 1.5},
                                     {7, FootState::kFlat, 1.5, 3}};
  const std::vector<FootPhase> out = repeated_phases(in, k, {1, 2, 2});
  // Cycle 0 spans 1..1.5, cycle 1 1.5..2: the flat end of one and the flat start of the next are
  // one plant.
  const std::vector<FootPhase> expected = {{7, FootState::kFlat, 0, 1.125},
                                           {7, FootState::kFree, 1.125, 1.25},
                                           {7, FootState::kFlat, 1.25, 1.625},
                                           {7, FootState::kFree, 1.625, 1.75},
                                           {7, FootState::kFlat, 1.75, 3}};
  EXPECT_EQ(out, expected);
  EXPECT_EQ(repeated_phases(in, k, {1, 2, 1}), in);
  // A key-time inside the cycle (canonical 2 of 0..4) stays in the first repetition: the
  // phases are repeated in seconds, not in canonical fractions.
  const std::vector<KeyTime> inner = times({0, 1, 1.25, 2, 3});
  const std::vector<FootPhase> stomp = {
      {7, FootState::kFlat, 0, 1.5}, {7, FootState::kFree, 1.5, 2}, {7, FootState::kFlat, 2, 4}};
  const std::vector<FootPhase> twice = repeated_phases(stomp, inner, {1, 3, 2});
  ASSERT_EQ(twice.size(), 5u);
  // Seconds with the second cycle: 0 1 1.25 3 4; the second lift-off at 2.125 s, canonical
  // 2 + 0.875 / 1.75 = 2.5.
  EXPECT_NEAR(twice[2].from, 2.0, 1e-12);
  EXPECT_NEAR(twice[3].from, 2.5, 1e-12);
  EXPECT_EQ(twice[3].state, FootState::kFree);
}

TEST(GestureRepeat, EveryCyclePlaysTheAuthoredOneAndTheSeamsAreSmooth) {
  const CharacterModel& m = humanoid();
  // The left elbow bends 0 -> 60 -> 0 degrees over the cycle 0.5..1.5 s.
  KeyframedCurves c;
  c.groups = m.all_groups();
  c.rotations.resize(size_t(m.bodypart_count()));
  RotationKeys& elbow = c.rotations[size_t(m.bodypart_index("L_Forearm"))];
  for (auto [t, deg] : {std::pair{0.0, 0.0}, {0.5, 0.0}, {1.0, 60.0}, {1.5, 0.0}, {2.0, 0.0}}) {
    elbow.times.push_back(t);
    elbow.values.push_back(axis_angle(Vec3(1, 0, 0), -deg * kDegToRad));
  }
  const ClipPtr clip = std::make_shared<KeyframedPrimitive>(m, c);
  const std::vector<KeyTime> k = times({0, 0.5, 1.5, 2});
  const ClipPtr r = repeat_cycle(clip, k, {1, 2, 3});
  EXPECT_DOUBLE_EQ(r->interval().end, 4.0);
  const int fa = m.bodypart_index("L_Forearm");
  const auto bend = [&](const Clip& x, double t) {
    return 2.0 * std::acos(std::min(1.0, std::abs(x.rotation(fa, t).w))) * kRadToDeg;
  };
  for (int cycle = 0; cycle < 3; ++cycle) {
    // Away from the seams (0.15 s either side) each cycle is the authored one.
    for (double f : {0.2, 0.35, 0.5, 0.65, 0.8}) {
      EXPECT_NEAR(bend(*r, 0.5 + cycle + f), bend(*clip, 0.5 + f), 1e-9) << cycle << " " << f;
    }
  }
  EXPECT_NEAR(bend(*r, 3.75), bend(*clip, 1.75), 1e-9);  // the tail after the last cycle
  // At each seam the bridge leaves the elbow near straight and the bend changes smoothly.
  for (double seam : {1.5, 2.5}) {
    EXPECT_LT(bend(*r, seam), 8.0);
    double worst = 0.0;
    for (double t = seam - 0.2; t < seam + 0.2; t += 1.0 / 30.0) {
      const double a = bend(*r, t), b = bend(*r, t + 1.0 / 30.0), c2 = bend(*r, t + 2.0 / 30.0);
      worst = std::max(worst, std::abs(c2 - 2 * b + a));
    }
    EXPECT_LT(worst, 3.0) << seam;  // degrees per frame per frame: no kink
  }
}

// ---- each gesture's declarations and invalid inputs

TEST(GestureModels, DeclarationsFollowTheirRows) {
  for (const std::string& name : gestures()) {
    SCOPED_TRACE(name);
    const MotionModelEntry& e = motion_model_entry(name);
    EXPECT_FALSE(e.goals.empty());
    for (const GoalDecl& g : e.goals) {
      EXPECT_NE(
          std::find(e.requirements.key_times.begin(), e.requirements.key_times.end(), g.key_time),
          e.requirements.key_times.end());
      EXPECT_GT(g.tolerance, 0.0);
    }
    EXPECT_EQ(e.align_key_time, e.requirements.key_times.front());
    EXPECT_FALSE(library().style_names(name).empty());
  }
}

TEST(GestureModels, FindingsOneInvalidInputAtATime) {
  EXPECT_EQ(findings("shrug", {}), "");
  EXPECT_EQ(findings("shrug", {set("shrug", "hold-duraton", "1")}),
            "error: motion model 'shrug' has no parameter 'hold-duraton', did you mean "
            "'hold-duration'?\n");
  EXPECT_EQ(findings("shrug", {set("shrug", "hold-duration", "11")}),
            "note: parameter 'hold-duration' = 11 is outside its legal range 0..10 s; clamped to "
            "10\n");
  EXPECT_EQ(findings("shrug", {set("shrug", "hand", "left")}),
            "error: motion model 'shrug' has no parameter 'hand'\n");
  EXPECT_THROW(parse_value(*find_decl(motion_model_entry("shrug").parameters, "hold-duration"),
                           "soon", humanoid()),
               Error);
}

// ---- sweeps

struct Measured {
  quality::Metrics metrics;
  MotionModelOutput output;
  bool solved = false;
  ClipPtr final_cut;
};

Measured perform(const std::string& model, const std::string& style,
                 std::vector<ParameterSetting> settings) {
  const EmptyWorld world;
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  script::ActorState state;
  script::perform(actor, state, {model, style, std::move(settings)}, library(), world);
  const script::FinalCut cut = script::solve_final_cut(actor, state);
  return {quality::measure_actor(actor, state, cut), state.actions[0].output,
          cut.engine.unsolved_frames.empty(), cut.clip};
}

// The legal values of a gesture's timing parameter the sweep tries.
std::vector<std::string> timing_values(const ParameterDecl& d) {
  if (d.type == ParameterType::kDuration) return {"0", "0.15", "0.4", "1", "2.5", "6"};
  std::vector<std::string> v;
  for (int n = 1; n <= int(d.max); n += n < 3 ? 1 : 2) v.push_back(std::to_string(n));
  return v;
}

void expect_within_bounds(const Measured& r, size_t goals) {
  EXPECT_TRUE(r.solved);
  ASSERT_EQ(r.metrics.goals.size(), goals);
  for (const quality::GoalResult& g : r.metrics.goals)
    EXPECT_TRUE(g.met) << g.name << " " << g.error;
  EXPECT_LT(r.metrics.skate_mm, 1.0);
  EXPECT_LT(r.metrics.penetration_mm, 5.0);
  EXPECT_EQ(r.metrics.limit_violations, 0);
  EXPECT_LT(r.metrics.pop_ratio, 2.0) << r.metrics.pop.handle << " frame " << r.metrics.pop.frame;
  EXPECT_EQ(r.metrics.com_outside_frames, 0);
}

TEST(GestureModels, SweptOverTimingAndSidesInEveryStyleWithinTheQualityBounds) {
  for (const std::string& name : gestures()) {
    const MotionModelEntry& e = motion_model_entry(name);
    const ParameterDecl* side = find_decl(e.parameters, "hand");
    if (!side) side = find_decl(e.parameters, "foot");
    const ParameterDecl* timing = nullptr;
    for (const ParameterDecl& d : e.parameters) {
      if (d.type == ParameterType::kDuration || d.type == ParameterType::kScalar) timing = &d;
    }
    const std::vector<std::string> sides =
        side ? std::vector<std::string>{"left", "right"} : std::vector<std::string>{""};
    for (const std::string& style : library().style_names(name)) {
      for (const std::string& s : sides) {
        for (const std::string& t :
             timing ? timing_values(*timing) : std::vector<std::string>{""}) {
          SCOPED_TRACE(name + " " + style + " " + s + " " + t);
          std::vector<ParameterSetting> settings;
          if (side) settings.push_back(set(name, side->name, s));
          if (timing) settings.push_back(set(name, timing->name, t));
          expect_within_bounds(perform(name, style, settings), e.goals.size());
        }
      }
    }
  }
}

TEST(GestureModels, HoldDurationStretchesTheHold) {
  for (double hold : {0.1, 0.4, 2.5}) {
    const Measured r =
        perform("shrug", "default", {set("shrug", "hold-duration", std::to_string(hold))});
    EXPECT_NEAR(r.output.key_times[2].seconds - r.output.key_times[1].seconds, hold, 1e-9);
  }
  // No hold is one frame (key-times fall on distinct frames).
  const Measured r = perform("shrug", "default", {set("shrug", "hold-duration", "0")});
  EXPECT_NEAR(r.output.key_times[2].seconds - r.output.key_times[1].seconds, 1.0 / 30.0, 1e-9);
}

TEST(GestureModels, AStyleSwapKeepsTheSettingsAndTheGoals) {
  // shrug's two styles (a 0.4 s held shrug, a quick dismissive one with a 0.2 s hold): an
  // explicit hold is kept, the same goals are promised and met.
  std::vector<std::string> names;
  for (const std::string& style : library().style_names("shrug")) {
    SCOPED_TRACE(style);
    const Measured r = perform("shrug", style, {set("shrug", "hold-duration", "1")});
    EXPECT_NEAR(r.output.key_times[2].seconds - r.output.key_times[1].seconds, 1.0, 1e-9);
    std::string goals;
    for (const quality::GoalResult& g : r.metrics.goals) {
      goals += g.name + " ";
      EXPECT_TRUE(g.met) << g.name;
    }
    names.push_back(goals);
  }
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[0], "left-palm right-palm ");
  EXPECT_EQ(names[0], names[1]);
}

TEST(GestureModels, RepetitionsRepeatTheCycle) {
  // fist-shake's cycle raise..shaken (0.35 s in its default style, 10 frames once on the
  // frames); three shakes by default.
  const auto cycle = [](const Measured& r) {
    return r.output.key_times[2].seconds - r.output.key_times[1].seconds;
  };
  const double one =
      cycle(perform("fist-shake", "default", {set("fist-shake", "repetitions", "1")}));
  EXPECT_NEAR(one, 10.0 / 30.0, 1e-9);
  for (int n : {2, 5}) {
    const Measured r =
        perform("fist-shake", "default", {set("fist-shake", "repetitions", std::to_string(n))});
    EXPECT_NEAR(cycle(r), n * one, 1e-9) << n;
    EXPECT_NEAR(r.output.key_times[3].seconds - r.output.key_times[2].seconds, 0.6, 1e-9) << n;
  }
  EXPECT_NEAR(cycle(perform("fist-shake", "default", {})), 3 * one, 1e-9);
  // foot-stomp: each repetition stomps again, the right foot lifting and striking each time.
  const Measured stomps = perform("foot-stomp", "default", {set("foot-stomp", "repetitions", "3")});
  int strikes = 0;
  for (const ActionInvariant& inv : stomps.output.invariants) {
    if (inv.plant && inv.handle.handle == "R_Foot.ball") ++strikes;
  }
  EXPECT_EQ(strikes, 4);  // planted from the start, then after each of 3 strikes
}

Vec3 handle_at(const Clip& clip, const std::string& handle, double t) {
  Pose p;
  clip.pose(t, p);
  return handle_position(humanoid(), p, humanoid().handle(handle));
}

TEST(GestureModels, TheStompingFootLiftsAndStrikesTheOtherStaysPlanted) {
  for (const char* foot : {"left", "right"}) {
    for (int n : {1, 3}) {
      SCOPED_TRACE(std::string(foot) + " " + std::to_string(n));
      const Measured r = perform(
          "foot-stomp", "default",
          {set("foot-stomp", "foot", foot), set("foot-stomp", "repetitions", std::to_string(n))});
      const std::string stomping = std::string(foot) == "left" ? "L_Foot" : "R_Foot";
      const std::string standing = std::string(foot) == "left" ? "R_Foot" : "L_Foot";
      const Clip& c = *r.final_cut;
      const TimeInterval span = c.interval();
      // The standing foot's ball and heel never leave where they stood (0.5 mm).
      for (const std::string h : {".ball", ".heel"}) {
        const Vec3 start = handle_at(c, standing + h, span.start);
        for (double t = span.start; t <= span.end; t += 1.0 / 30.0)
          EXPECT_LT(glm::length(handle_at(c, standing + h, t) - start), 5e-4) << h << " " << t;
      }
      // The stomping ball rises at least 12 cm once per stomp and comes down on its place.
      const Vec3 place = handle_at(c, stomping + ".ball", span.start);
      int lifts = 0;
      bool up = false;
      for (double t = span.start; t <= span.end; t += 1.0 / 30.0) {
        const double height = handle_at(c, stomping + ".ball", t).y - place.y;
        if (!up && height > 0.12) ++lifts;
        up = height > 0.05 ? up || height > 0.12 : false;
      }
      EXPECT_EQ(lifts, n);
      const double strike = r.output.key_times[2].seconds;
      EXPECT_LT(glm::length(handle_at(c, stomping + ".ball", strike) - place), 1e-3);
      EXPECT_LT(glm::length(handle_at(c, stomping + ".ball", span.end) - place), 1e-3);
      EXPECT_LT(r.metrics.skate_mm, 1.0);
    }
  }
}

TEST(GestureModels, TheFistIsShakenAtItsTargetWithinTheQualityBounds) {
  // Ahead, to either side, high, low and far, with both hands and a few shakes: the aim is met
  // at raise (3 degrees) and the rest of the bounds hold.
  for (const char* hand : {"left", "right"}) {
    for (const char* target :
         {"0,1.7,3", "2,1.5,2", "-2,1.5,2", "0.5,3,2", "0,0.6,2", "-5,2,10", "3,2.5,1"}) {
      for (const char* n : {"1", "4"}) {
        SCOPED_TRACE(std::string(hand) + " " + target + " " + n);
        const Measured r =
            perform("fist-shake", "default",
                    {set("fist-shake", "hand", hand), set("fist-shake", "target", target),
                     set("fist-shake", "repetitions", n)});
        expect_within_bounds(r, 2);
        ASSERT_TRUE(r.metrics.goal_error_deg.has_value());
        EXPECT_LT(*r.metrics.goal_error_deg, 3.0);
      }
    }
  }
  // The default target is where the style's fist points, 3 m from the shoulder: no correction.
  const Measured d = perform("fist-shake", "default", {});
  EXPECT_LT(*d.metrics.goal_error_deg, 0.1);
}

TEST(GestureModels, ADurationOfCyclesIsFilledWithWholeCycles) {
  // catch-breath's breath (bent..rise) is 0.75 s; none is squeezed below 3/4 of that.
  for (auto [hold, cycles] : {std::pair{0.5, 0}, {0.6, 1}, {1.0, 1}, {1.2, 2}, {3.0, 5}}) {
    const Measured r = perform("catch-breath", "default",
                               {set("catch-breath", "hold-duration", std::to_string(hold))});
    const std::vector<KeyTime>& k = r.output.key_times;
    EXPECT_NEAR(k[2].seconds - k[1].seconds, hold, 0.5 / 30.0 * std::max(cycles, 1)) << hold;
  }
}

TEST(GestureModels, FindingsForRepetitionsAndFeet) {
  EXPECT_EQ(findings("fist-shake", {set("fist-shake", "repetitions", "2.5")}),
            "error: parameter 'repetitions' = 2.5 is not a whole number of cycles\n");
  EXPECT_EQ(findings("fist-shake", {set("fist-shake", "repetitions", "0")}),
            "note: parameter 'repetitions' = 0 is outside its legal range 1..12; clamped to 1\n");
  EXPECT_EQ(findings("fist-shake", {set("fist-shake", "target", "0,1.5,-2")}),
            "note: parameter 'target' = 0,1.5,-2 is outside its legal range x -20..20, y -1..20, "
            "z 0.5..50 m; clamped to 0,1.5,0.5\n");
  EXPECT_EQ(findings("fist-shake", {set("fist-shake", "target", "bob:R_Hand.palm")}),
            "error: parameter 'target': no actor handle 'bob:R_Hand.palm' in the world\n");
  EXPECT_EQ(findings("foot-stomp", {set("foot-stomp", "hand", "left")}),
            "error: motion model 'foot-stomp' has no parameter 'hand'\n");
  EXPECT_THROW(parse_value(*find_decl(motion_model_entry("foot-stomp").parameters, "foot"),
                           "middle", humanoid()),
               Error);
}

}  // namespace
}  // namespace shaker::motion
