// check-watch through the whole pipeline: validation findings first, one invalid input at a
// time, then the action end to end (parameters -> clip -> rough-cut -> invariants -> final-cut)
// measured in metres and degrees.
#include <gtest/gtest.h>

#include "core/error.h"
#include "ik/position_constraints.h"
#include "motion/models/models.h"
#include "quality/action_metrics.h"
#include "script/actor.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "style/canonical_time.h"

namespace shaker::motion {
namespace {

struct Fixture {
  StyleLibrary styles{std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid()};
  EmptyWorld world;
  const MotionModelEntry& entry = motion_model_entry("check-watch");
  std::unique_ptr<MotionModel> model = entry.factory();
  PreparedStylePtr style = styles.load(entry, "default");

  ActionInputs inputs(std::vector<ParameterSetting> settings = {}) {
    script::ActorModel a{"a", &humanoid(), {}, std::nullopt};
    return {.model = &humanoid(),
            .style = style.get(),
            .settings = std::move(settings),
            .start = script::action_start(a, {}),
            .world = &world};
  }
};

ParameterSetting set(const std::string& name, const std::string& text) {
  const ParameterDecl* d = find_decl(motion_model_entry("check-watch").parameters, name);
  if (!d) return {name, {}};
  return {name, parse_value(*d, text, humanoid())};
}

std::string errors(const std::vector<Finding>& f) {
  std::string s;
  for (const Finding& x : f) s += (x.error ? "error: " : "note: ") + x.message + "\n";
  return s;
}

TEST(CheckWatchModel, FindingsOneInvalidInputAtATime) {
  Fixture f;
  EXPECT_EQ(errors(f.model->validate(f.inputs())), "");
  EXPECT_EQ(errors(f.model->validate(f.inputs({set("hold-duraton", "1")}))),
            "error: motion model 'check-watch' has no parameter 'hold-duraton', did you mean "
            "'hold-duration'?\n");
  EXPECT_EQ(errors(f.model->validate(f.inputs({set("hold-duration", "12")}))),
            "note: parameter 'hold-duration' = 12 is outside its legal range 0..10 s; clamped "
            "to 10\n");
  EXPECT_EQ(errors(f.model->validate(f.inputs({set("hand", "left"), set("hand", "right")}))),
            "error: parameter 'hand' is set twice\n");
  ActionInputs no_style = f.inputs();
  no_style.style = nullptr;
  EXPECT_EQ(errors(f.model->validate(no_style)), "error: no style\n");
  ActionInputs no_world = f.inputs();
  no_world.world = nullptr;
  EXPECT_EQ(errors(f.model->validate(no_world)), "error: no world view\n");
  ActionInputs bad_start = f.inputs();
  bad_start.start.pose.root.x = std::nan("");
  EXPECT_EQ(errors(f.model->validate(bad_start)),
            "error: the actor's starting state is not finite\n");
  EXPECT_THROW(f.model->execute(no_style), Error);
}

// The angle between the eyes' gaze (+Z of the Head) and the direction to the watch face.
double gaze_error_deg(const CharacterModel& m, const Pose& p, const BodyPoint& watch) {
  std::vector<Transform> w(size_t(m.bodypart_count()));
  world_transforms(m, p, w);
  const Handle& eyes = m.handle("Head.eyes");
  const Vec3 from = w[eyes.bodypart].apply(eyes.point);
  const Vec3 to = w[watch.bodypart].apply(watch.point);
  const Vec3 axis = w[eyes.bodypart].rotation * Vec3(0, 0, 1);
  return std::acos(std::clamp(glm::dot(axis, glm::normalize(to - from)), -1.0, 1.0)) * kRadToDeg;
}

struct Performed {
  script::ActorState state;
  script::FinalCut cut;
};

Performed perform(std::vector<ParameterSetting> settings) {
  Fixture f;
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  Performed p;
  script::perform(actor, p.state, {"check-watch", "default", std::move(settings)}, f.styles,
                  f.world);
  p.cut = script::solve_final_cut(actor, p.state);
  return p;
}

TEST(CheckWatchModel, BothHandsLookAtTheWatchWithFeetPlanted) {
  const CharacterModel& m = humanoid();
  for (const char* hand : {"left", "right"}) {
    SCOPED_TRACE(hand);
    const Performed p = perform({set("hand", hand)});
    const MotionModelOutput& out = p.state.actions[0].output;
    EXPECT_TRUE(p.cut.engine.unsolved_frames.empty());
    ASSERT_EQ(out.goals.size(), 1u);
    const BodyPoint watch = *out.goals[0].target_point;
    EXPECT_EQ(m.bodypart(watch.bodypart).name,
              std::string(hand) == "left" ? "L_Forearm" : "R_Forearm");
    // Every frame of the hold (look .. lower) keeps the eyes on the watch.
    const double look = out.key_times[2].seconds, lower = out.key_times[3].seconds;
    for (double t = look; t <= lower; t += 1.0 / 30.0) {
      Pose pose;
      p.cut.clip->pose(t, pose);
      // The gaze follows the watch as the rough-cut moves it (motion/invariant.h); the final-cut's
      // forearm is a few millimetres off it: 0.67 deg at most here.
      EXPECT_LT(gaze_error_deg(m, pose, watch), 1.0) << t;
    }
    // Balls and heels stay within half a millimetre of where they started.
    Pose first;
    p.cut.clip->pose(0.0, first);
    for (const char* h : {"L_Foot.ball", "R_Foot.ball", "L_Foot.heel", "R_Foot.heel"}) {
      const Vec3 start = handle_position(m, first, m.handle(h));
      for (int i = 0; i < p.cut.clip->frames().frame_count; ++i) {
        Pose pose;
        p.cut.clip->pose(p.cut.clip->frame_time(i), pose);
        const Vec3 d = handle_position(m, pose, m.handle(h)) - start;
        EXPECT_LT(glm::length(d), 5e-4) << h << " " << i;
      }
    }
  }
}

// Every 0.02 s up to 0.7 s (the impatient style's short holds, where a four-frame hold once
// popped), every 0.1 s up to 1.4 s (the default style's), and two long stretches.
std::vector<double> sweep_holds() {
  std::vector<double> h;
  for (int i = 0; i <= 35; ++i) h.push_back(0.02 * i);
  for (int i = 8; i <= 14; ++i) h.push_back(0.1 * i);
  h.push_back(2.7);
  h.push_back(6.0);
  return h;
}

TEST(CheckWatchModel, SweepsHandsAndHoldsInEveryStyleWithinTheQualityBounds) {
  Fixture f;
  for (const std::string& style : f.styles.style_names("check-watch")) {
    for (const char* hand : {"left", "right"}) {
      for (double hold : sweep_holds()) {
        SCOPED_TRACE(style + " " + hand + " " + std::to_string(hold));
        script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
        script::ActorState state;
        script::perform(
            actor, state,
            {"check-watch", style, {set("hand", hand), set("hold-duration", std::to_string(hold))}},
            f.styles, f.world);
        const script::FinalCut cut = script::solve_final_cut(actor, state);
        const quality::Metrics m = quality::measure_actor(actor, state, cut);
        ASSERT_TRUE(m.goal_error_deg.has_value());
        EXPECT_LT(*m.goal_error_deg, 2.0);
        EXPECT_LT(m.skate_mm, 1.0);
        EXPECT_LT(m.penetration_mm, 5.0);
        EXPECT_EQ(m.limit_violations, 0);
        // A hold shorter than the style's own (default 1.2 s, impatient 0.5 s) is held still at
        // look (frozen_hold, check_watch.cc). With the Hermite steadying it had, this dense sweep
        // found impatient at 0.12-0.14 s 2.78 and 0.38 s 2.11; now 1.88 at most (0-0.04 s).
        EXPECT_LT(m.pop_ratio, 2.0) << m.pop.handle << " frame " << m.pop.frame;
        EXPECT_EQ(m.com_outside_frames, 0);
        EXPECT_TRUE(cut.engine.unsolved_frames.empty());
      }
    }
  }
}

TEST(CheckWatchModel, HoldDurationStretchesTheHold) {
  for (double hold : {0.3, 1.2, 2.5}) {
    const Performed p = perform({set("hold-duration", std::to_string(hold))});
    const std::vector<KeyTime>& k = p.state.actions[0].output.key_times;
    EXPECT_NEAR(k[3].seconds - k[2].seconds, hold, 1e-12);
    EXPECT_NEAR(p.state.rough_cut->interval().end, k.back().seconds, 1e-9);
  }
}

TEST(CheckWatchModel, DefaultsComeFromTheStyle) {
  Fixture f;
  const std::vector<BoundParameter> b = f.model->bind(f.inputs());
  EXPECT_EQ(bound(b, "hold-duration").value.number, 1.2);  // the style's `defaults`
  EXPECT_EQ(bound(b, "hold-duration").source, ValueSource::kStyle);
  EXPECT_EQ(bound(b, "hand").value.word, "left");  // the base motion's handedness
  EXPECT_EQ(bound(b, "hand").source, ValueSource::kModel);
  EXPECT_TRUE(bound(b, "look").value.flag);
}

TEST(CheckWatchModel, DeterministicFinalCut) {
  const Performed a = perform({set("hand", "right")}), b = perform({set("hand", "right")});
  EXPECT_EQ(a.cut.clip->frames().rotations, b.cut.clip->frames().rotations);
  EXPECT_EQ(a.cut.clip->frames().root, b.cut.clip->frames().root);
}

}  // namespace
}  // namespace shaker::motion

namespace shaker::motion {
namespace {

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

TEST(CheckWatchModel, StanceAnalyserInsertsAStepFromAStaggeredStance) {
  const CharacterModel& m = humanoid();
  Fixture f;
  script::ActorModel actor{"a", &m, {}, staggered(0.15)};
  script::ActorState state;
  script::perform(actor, state, {"check-watch", "default", {}}, f.styles, f.world);
  const script::FinalCut cut = script::solve_final_cut(actor, state);
  const MotionModelOutput& out = state.actions[0].output;
  ASSERT_EQ(out.reports.size(), 1u);
  EXPECT_EQ(out.reports[0], "L_Foot: step inserted from where the foot stands");
  EXPECT_TRUE(cut.engine.unsolved_frames.empty());
  // The left ball starts where the actor stood, lifts, and lands where the style plants it.
  const Handle& ball = m.handle("L_Foot.ball");
  Pose first, mid, last;
  cut.clip->pose(0.0, first);
  cut.clip->pose(0.2, mid);
  cut.clip->pose(cut.clip->interval().end, last);
  const Vec3 rest_ball = handle_position(m, m.rest_pose(), ball);
  EXPECT_NEAR(handle_position(m, first, ball).z, rest_ball.z + 0.15, 1e-3);
  EXPECT_GT(handle_position(m, mid, ball).y, rest_ball.y + 0.03);
  EXPECT_NEAR(glm::length(handle_position(m, last, ball) - rest_ball), 0.0, 1e-3);
  // The right foot, already where the style puts it, never moves.
  const Handle& right = m.handle("R_Foot.ball");
  EXPECT_NEAR(glm::length(handle_position(m, last, right) - handle_position(m, first, right)), 0.0,
              5e-4);
}

}  // namespace
}  // namespace shaker::motion
