// reach through the whole pipeline, measured by the quality metrics: sweeps over the legal range
// of each hand in every style, a style swap, the range policies, the defaults, and a base motion
// reproduced by its own parameters.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/error.h"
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

ParameterSetting set(const std::string& name, const std::string& text) {
  const ParameterDecl* d = find_decl(motion_model_entry("reach").parameters, name);
  if (!d) return {name, {}};
  return {name, parse_value(*d, text, humanoid())};
}

std::string point(const Vec3& p) {
  return format_number(p.x) + "," + format_number(p.y) + "," + format_number(p.z);
}

struct Reached {
  script::ActorState state;
  script::FinalCut cut;
  quality::Metrics metrics;
};

Reached reach(const std::string& style, std::vector<ParameterSetting> settings) {
  const EmptyWorld world;
  const script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  Reached r;
  script::perform(actor, r.state, {"reach", style, std::move(settings)}, library(), world);
  r.cut = script::solve_final_cut(actor, r.state);
  r.metrics = quality::measure_actor(actor, r.state, r.cut);
  return r;
}

// The bounds, the pop ratio under 2 everywhere (the dense sweep's worst is 1.59 since
// the gaze is keyed on the groups that carry the hand it watches).
void expect_quality(const Reached& r, const std::string& what, double pop_bound = 2.0) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(r.metrics.goal_error_mm.has_value());
  EXPECT_LT(*r.metrics.goal_error_mm, 10.0);
  EXPECT_LT(r.metrics.skate_mm, 1.0);
  EXPECT_LT(r.metrics.penetration_mm, 5.0);
  EXPECT_EQ(r.metrics.limit_violations, 0);
  EXPECT_EQ(r.metrics.com_outside_frames, 0);
  EXPECT_LT(r.metrics.pop_ratio, pop_bound);
  EXPECT_TRUE(r.cut.engine.unsolved_frames.empty());
}

// The box of the hand's own base motions (the clamp's range without its margin).
void hand_box(const PreparedStyle& s, bool left, Vec3& lo, Vec3& hi) {
  lo = Vec3(1e9);
  hi = Vec3(-1e9);
  for (const PreparedBaseMotion& b : s.base_motions()) {
    const Annotation* a = b.source->find_annotation("target");
    Vec3 p(a->values[0], a->values[1], a->values[2]);
    if (left != (b.source->handedness == Handedness::kLeft)) p.x = -p.x;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

TEST(ReachModel, FindingsOneInvalidInputAtATime) {
  const MotionModelEntry& e = motion_model_entry("reach");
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
  EXPECT_EQ(findings({set("target", "bob:R_Hand.palm")}),
            "error: parameter 'target': no actor handle 'bob:R_Hand.palm' in the world\n");
  EXPECT_EQ(findings({set("target", "body:ball")}),
            "error: parameter 'target': no rigid body 'ball' in the world\n");
  EXPECT_EQ(findings({set("target", "0.2,3,0.4")}),
            "note: parameter 'target' = 0.2,3,0.4 is outside its legal range x -0.9..0.9, y "
            "0..2.3, z -0.2..1 m; clamped to 0.2,2.3,0.4\n");
  EXPECT_EQ(findings({set("tagret", "0.2,1,0.4")}),
            "error: motion model 'reach' has no parameter 'tagret', did you mean 'target'?\n");
}

TEST(ReachModel, SweepsTheLegalRangeWithBothHandsInEveryStyle) {
  const MotionModelEntry& e = motion_model_entry("reach");
  double worst = 0.0;
  int over_two = 0, count = 0;
  for (const std::string& style : library().style_names("reach")) {
    const PreparedStylePtr s = library().load(e, style);
    for (const char* hand : {"left", "right"}) {
      Vec3 lo, hi;
      hand_box(*s, std::string(hand) == "left", lo, hi);
      for (double fx : {0.0, 0.3, 0.5, 0.8, 1.0}) {
        for (double fy : {0.0, 0.25, 0.5, 0.75, 1.0}) {
          for (double fz : {0.0, 0.4, 1.0}) {
            const Vec3 t = lo + (hi - lo) * Vec3(fx, fy, fz);
            const Reached r = reach(style, {set("target", point(t)), set("hand", hand)});
            expect_quality(r, style + " " + hand + " " + point(t));
            worst = std::max(worst, r.metrics.pop_ratio);
            over_two += r.metrics.pop_ratio >= 2.0;
            ++count;
          }
        }
      }
    }
  }
  EXPECT_EQ(count, 300);
  EXPECT_EQ(over_two, 0);
  std::printf("reach sweep: %d targets, worst pop ratio %.2f, %d at or over 2\n", count, worst,
              over_two);
}

TEST(ReachModel, BothStylesMeetTheSameExplicitGoal) {
  for (const std::string& style : library().style_names("reach")) {
    const Reached r = reach(style, {set("target", "0.1,1.2,0.45"), set("hold-duration", "0.8")});
    expect_quality(r, style);
    const std::vector<BoundParameter>& p = r.state.actions[0].output.parameters;
    EXPECT_EQ(bound(p, "target").value.target.point, Vec3(0.1, 1.2, 0.45));
    EXPECT_EQ(bound(p, "target").source, ValueSource::kExplicit);
    EXPECT_EQ(bound(p, "hand").value.word, "left");  // the target's side
    const std::vector<KeyTime>& k = r.state.actions[0].output.key_times;
    EXPECT_NEAR(k[2].seconds - k[1].seconds, 0.8, 1e-12);
  }
}

TEST(ReachModel, TheDefaultTargetIsWhereTheBaseMotionsReach) {
  const MotionModelEntry& e = motion_model_entry("reach");
  for (const std::string& style : library().style_names("reach")) {
    const PreparedStylePtr s = library().load(e, style);
    // Each base motion's annotated target is where its own palm is at its touch key-time.
    for (const PreparedBaseMotion& b : s->base_motions()) {
      const Annotation* a = b.source->find_annotation("target");
      Pose p;
      b.clip->pose(b.source->key_times[1].seconds, p);
      const char* palm = b.source->handedness == Handedness::kLeft ? "L_Hand.palm" : "R_Hand.palm";
      const Vec3 at = handle_position(humanoid(), p, humanoid().handle(palm));
      EXPECT_LT(glm::length(at - Vec3(a->values[0], a->values[1], a->values[2])), 0.002)
          << style << " " << b.source->name;
    }
    const Reached r = reach(style, {});
    expect_quality(r, style + " default");
    const Annotation* first = s->base_motions().front().source->find_annotation("target");
    EXPECT_EQ(bound(r.state.actions[0].output.parameters, "target").value.target.point,
              Vec3(first->values[0], first->values[1], first->values[2]));
  }
}

TEST(ReachModel, ABaseMotionsOwnParametersReproduceIt) {
  const MotionModelEntry& e = motion_model_entry("reach");
  const PreparedStylePtr s = library().load(e, "default");
  const PreparedBaseMotion& b = s->base_motions()[3];
  const Annotation* a = b.source->find_annotation("target");
  const Vec3 t(a->values[0], a->values[1], a->values[2]);
  const double hold = b.source->key_times[2].seconds - b.source->key_times[1].seconds;
  const Reached r = reach("default", {set("target", point(t)), set("hand", "right"),
                                      set("hold-duration", format_number(hold))});
  const ClipPtr& motion = r.state.actions[0].output.motion;
  for (double u : {0.0, 0.3, 0.9, 1.0, 1.4, 2.0}) {
    const double at = std::min(u, b.source->key_times.back().seconds);
    Pose x, y;
    motion->pose(at, x);
    b.clip->pose(at, y);
    for (int p = 0; p < humanoid().bodypart_count(); ++p) {
      EXPECT_LT(angle_between(x.rotations[p], y.rotations[p]), 1e-6) << at << " " << p;
    }
    EXPECT_LT(glm::length(x.root - y.root), 1e-7);
  }
}

TEST(ReachModel, AStyleSwapKeepsTheExplicitParameters) {
  const std::vector<ParameterSetting> settings = {set("target", "-0.3,0.9,0.5"),
                                                  set("hand", "right")};
  const Reached a = reach("default", settings), b = reach("eager", settings);
  for (const Reached* r : {&a, &b}) {
    expect_quality(*r, r->state.actions[0].style->name());
    EXPECT_EQ(bound(r->state.actions[0].output.parameters, "target").value.target.point,
              Vec3(-0.3, 0.9, 0.5));
    EXPECT_EQ(bound(r->state.actions[0].output.parameters, "hand").value.word, "right");
  }
  // Different styles, different motions.
  EXPECT_NE(a.cut.clip->frames().frame_count, b.cut.clip->frames().frame_count);
}

TEST(ReachModel, ATargetBeyondTheHandsReachIsClampedAndReported) {
  const Reached r = reach("default", {set("target", "0.8,1.0,0.4"), set("hand", "right")});
  const std::vector<std::string>& reports = r.state.actions[0].output.reports;
  ASSERT_FALSE(reports.empty());
  EXPECT_NE(reports[0].find("is beyond the right hand's reach in this style"), std::string::npos)
      << reports[0];
  expect_quality(r, "clamped");
}

}  // namespace
}  // namespace shaker::motion
