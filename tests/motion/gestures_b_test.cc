// head-shake (three styles), relief-wipe and sigh on the table-driven gesture model
// (motion/gesture_model.h): invalid inputs one at a time, each swept over its legal timing values
// and sides in every style through the whole pipeline within the quality bounds, the styles of
// head-shake meeting the same goals with the same explicit parameters, and what each gesture
// does measured in degrees and metres.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "motion/models/models.h"
#include "quality/action_metrics.h"
#include "script/actor.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::motion {
namespace {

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

TEST(GesturesB, FindingsOneInvalidInputAtATime) {
  for (const char* m : {"head-shake", "relief-wipe", "sigh"}) EXPECT_EQ(findings(m, {}), "") << m;
  EXPECT_EQ(findings("head-shake", {set("head-shake", "repetition", "2")}),
            "error: motion model 'head-shake' has no parameter 'repetition', did you mean "
            "'repetitions'?\n");
  EXPECT_EQ(findings("head-shake", {set("head-shake", "repetitions", "2.5")}),
            "error: parameter 'repetitions' = 2.5 is not a whole number of cycles\n");
  EXPECT_EQ(findings("head-shake", {set("head-shake", "repetitions", "9")}),
            "note: parameter 'repetitions' = 9 is outside its legal range 1..6; clamped to 6\n");
  EXPECT_EQ(findings("head-shake", {set("head-shake", "repetitions", "0")}),
            "note: parameter 'repetitions' = 0 is outside its legal range 1..6; clamped to 1\n");
  EXPECT_EQ(findings("relief-wipe", {set("relief-wipe", "hold-duration", "1")}),
            "error: motion model 'relief-wipe' has no parameter 'hold-duration'\n");
  EXPECT_EQ(findings("relief-wipe",
                     {set("relief-wipe", "hand", "left"), set("relief-wipe", "hand", "right")}),
            "error: parameter 'hand' is set twice\n");
  EXPECT_EQ(findings("sigh", {set("sigh", "hold-duration", "12")}),
            "note: parameter 'hold-duration' = 12 is outside its legal range 0..10 s; clamped to "
            "10\n");
  EXPECT_EQ(findings("sigh", {set("sigh", "hand", "left")}),
            "error: motion model 'sigh' has no parameter 'hand'\n");
  const ParameterDecl& hand = *find_decl(motion_model_entry("relief-wipe").parameters, "hand");
  EXPECT_THROW(parse_value(hand, "middle", humanoid()), Error);
  const ParameterDecl& reps =
      *find_decl(motion_model_entry("head-shake").parameters, "repetitions");
  EXPECT_THROW(parse_value(reps, "twice", humanoid()), Error);
}

struct Measured {
  script::ActorState state;
  script::FinalCut cut;
  quality::Metrics metrics;
};

Measured perform(const std::string& model, const std::string& style,
                 std::vector<ParameterSetting> settings) {
  const EmptyWorld world;
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  Measured r;
  script::perform(actor, r.state, {model, style, std::move(settings)}, library(), world);
  r.cut = script::solve_final_cut(actor, r.state);
  r.metrics = quality::measure_actor(actor, r.state, r.cut);
  return r;
}

void expect_within_bounds(const Measured& r, size_t goals) {
  EXPECT_TRUE(r.cut.engine.unsolved_frames.empty());
  ASSERT_EQ(r.metrics.goals.size(), goals);
  for (const quality::GoalResult& g : r.metrics.goals)
    EXPECT_TRUE(g.met) << g.name << " " << g.error << " mm";
  EXPECT_LT(r.metrics.skate_mm, 1.0);
  EXPECT_LT(r.metrics.penetration_mm, 5.0);
  EXPECT_EQ(r.metrics.limit_violations, 0);
  EXPECT_LT(r.metrics.pop_ratio, 2.0) << r.metrics.pop.handle << " frame " << r.metrics.pop.frame;
  EXPECT_EQ(r.metrics.com_outside_frames, 0);
}

TEST(GesturesB, HeadShakeSweptOverRepetitionsInEveryStyle) {
  const std::vector<std::string> styles = library().style_names("head-shake");
  EXPECT_EQ(styles, (std::vector<std::string>{"default", "dejected", "disbelief", "no"}));
  for (const std::string& style : styles) {
    for (int n : {1, 2, 3, 4, 6}) {
      SCOPED_TRACE(style + " " + std::to_string(n));
      expect_within_bounds(
          perform("head-shake", style, {set("head-shake", "repetitions", std::to_string(n))}), 1);
    }
  }
}

TEST(GesturesB, ReliefWipeWithEitherHandWithinTheBounds) {
  for (const char* hand : {"left", "right"}) {
    SCOPED_TRACE(hand);
    const Measured r = perform("relief-wipe", "default", {set("relief-wipe", "hand", hand)});
    expect_within_bounds(r, 1);
    // The goals are on the head: the wiping hand's palm is its own (mirrored for the left).
    EXPECT_EQ(r.state.actions[0].output.goals[0].handle.handle,
              std::string(hand) == "left" ? "L_Hand.palm" : "R_Hand.palm");
  }
}

TEST(GesturesB, SighSweptOverItsSlumpWithinTheBounds) {
  for (const char* hold : {"0", "0.15", "0.5", "1.5", "4"}) {
    SCOPED_TRACE(hold);
    const Measured r = perform("sigh", "default", {set("sigh", "hold-duration", hold)});
    expect_within_bounds(r, 1);
    const std::vector<KeyTime>& k = r.state.actions[0].output.key_times;
    // The hold on whole frames (at least one).
    EXPECT_NEAR(k[3].seconds - k[2].seconds, std::max(std::stod(hold), 1.0 / 30.0), 0.51 / 30.0);
  }
}

// The head's turn against the chest (degrees, + to the actor's left) at time t of the final-cut.
double head_turn_deg(const Measured& r, double t) {
  const CharacterModel& m = humanoid();
  Pose p;
  r.cut.clip->pose(t, p);
  std::vector<Transform> w(size_t(m.bodypart_count()));
  world_transforms(m, p, w);
  const Vec3 face = glm::conjugate(w[size_t(m.bodypart_index("Chest"))].rotation) *
                    (w[size_t(m.bodypart_index("Head"))].rotation * Vec3(0, 0, 1));
  return std::atan2(face.x, face.z) * kRadToDeg;
}

TEST(GesturesB, HeadShakeStylesKeepTheGoalsAndSwingAsOftenAsAsked) {
  // Style swaps keep the explicit repetitions and meet the same goal; each style swings the head
  // to each side as often as asked, as far as the style turns it.
  // The head's turn against the chest as the final-cut measures it (the neck's bow and tilt
  // add to the keyed twist: no 32, dejected 18, disbelief 40 degrees).
  struct Turn {
    const char* style;
    double left, right;
  };
  const Turn turns[] = {{"no", 33.1, -32.2}, {"dejected", 22.2, -21.2}, {"disbelief", 42.8, -40.8}};
  for (const auto& [style, to_left, to_right] : turns) {
    SCOPED_TRACE(style);
    const Measured r = perform("head-shake", style, {set("head-shake", "repetitions", "3")});
    const MotionModelOutput& out = r.state.actions[0].output;
    ASSERT_EQ(out.goals.size(), 1u);
    EXPECT_EQ(out.goals[0].name, "eyes-turned");
    EXPECT_TRUE(r.metrics.goals[0].met);
    EXPECT_EQ(bound(out.parameters, "repetitions").value.number, 3.0);
    EXPECT_EQ(bound(out.parameters, "repetitions").source, ValueSource::kExplicit);
    // Over shake .. stop the head crosses the chest's front six times (left, right, ... left)
    // and reaches the style's turn each way.
    int crossings = 0;
    double left = -90.0, right = 90.0, last = head_turn_deg(r, out.key_times[1].seconds);
    for (double t = out.key_times[1].seconds; t <= out.key_times[2].seconds + 1e-9; t += 1.0 / 30) {
      const double a = head_turn_deg(r, t);
      if ((a > 0.0) != (last > 0.0)) ++crossings;
      left = std::max(left, a);
      right = std::min(right, a);
      last = a;
    }
    EXPECT_EQ(crossings, 6);
    EXPECT_NEAR(left, to_left, 0.1);
    EXPECT_NEAR(right, to_right, 0.1);
    // It ends facing front.
    EXPECT_NEAR(head_turn_deg(r, out.key_times.back().seconds), 0.0, 0.5);
  }
}

TEST(GesturesB, DefaultHeadShakeIsNo) {
  const Measured a = perform("head-shake", "default", {});
  const Measured b = perform("head-shake", "no", {});
  EXPECT_EQ(a.cut.clip->frames().rotations, b.cut.clip->frames().rotations);
  EXPECT_EQ(bound(a.state.actions[0].output.parameters, "repetitions").value.number, 2.0);
}

TEST(GesturesB, TheWipeCrossesTheBrowAndTheSighSlumps) {
  const CharacterModel& m = humanoid();
  const Measured wipe = perform("relief-wipe", "default", {});
  const std::vector<KeyTime>& k = wipe.state.actions[0].output.key_times;
  // In the head's frame: the palm in front of the brow, from the left temple to the right one.
  auto in_head = [&](const Measured& r, const char* handle, const char* part, double t) {
    Pose p;
    r.cut.clip->pose(t, p);
    std::vector<Transform> w(size_t(m.bodypart_count()));
    world_transforms(m, p, w);
    const Transform& h = w[size_t(m.bodypart_index(part))];
    return Vec3(glm::conjugate(h.rotation) *
                (handle_position(m, p, m.handle(handle)) - h.translation));
  };
  const Vec3 at_brow = in_head(wipe, "R_Hand.palm", "Head", k[1].seconds);
  const Vec3 across = in_head(wipe, "R_Hand.palm", "Head", k[2].seconds);
  EXPECT_GT(at_brow.x, 0.0);   // the left side
  EXPECT_LT(across.x, -0.05);  // past the right temple
  EXPECT_GT(at_brow.z, 0.1);   // in front of the face
  EXPECT_GT(at_brow.y, 0.08);  // brow height (the eyes are 8 cm up)
  const Measured sigh = perform("sigh", "default", {});
  const std::vector<KeyTime>& s = sigh.state.actions[0].output.key_times;
  const double rest = handle_position(m, m.rest_pose(), m.handle("Head.eyes")).y;
  auto eyes_y = [&](double t) {
    Pose p;
    sigh.cut.clip->pose(t, p);
    return handle_position(m, p, m.handle("Head.eyes")).y;
  };
  EXPECT_GT(eyes_y(s[1].seconds), rest);         // drawn up with the breath
  EXPECT_LT(eyes_y(s[2].seconds), rest - 0.05);  // slumped at least 5 cm
  EXPECT_NEAR(eyes_y(s.back().seconds), rest, 0.002);
}

}  // namespace
}  // namespace shaker::motion
