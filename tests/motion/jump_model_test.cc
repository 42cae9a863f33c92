// jump through the whole pipeline: validation findings one invalid input at a time, then every
// style swept over landings forward, sideways, back and in place, turns, clearances, and up onto
// and down off a platform, measured by the quality metrics and by the flight itself (the final
// cut's centre of mass fitted by a parabola over the flight frames), the scary story's jump
// over a 1 m gap, a style swap, and jumps segued into and out of other models by the director.
#include <gtest/gtest.h>

#include <cmath>

#include "../script/director_fixture.h"
#include "core/error.h"
#include "motion/jump_flight.h"
#include "quality/action_metrics.h"
#include "script/actor.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "skeleton/shape.h"

namespace shaker::motion {
namespace {

StyleLibrary& library() {
  static StyleLibrary styles(std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid());
  return styles;
}

ParameterSetting set(const std::string& name, const std::string& text) {
  const ParameterDecl* d = find_decl(motion_model_entry("jump").parameters, name);
  if (!d) return {name, {}};
  return {name, parse_value(*d, text, humanoid())};
}

struct Jumped {
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  script::ActorState state;
  script::FinalCut cut;
  quality::Metrics metrics;
  const script::PerformedAction* action() const { return &state.actions[0]; }
};

Jumped jump(const std::string& style, std::vector<ParameterSetting> settings,
            const ActorFrame& start = {}) {
  const EmptyWorld world;
  Jumped r;
  r.actor.start = start;
  script::perform(r.actor, r.state, {"jump", style, std::move(settings)}, library(), world);
  r.cut = script::solve_final_cut(r.actor, r.state);
  r.metrics = quality::measure_actor(r.actor, r.state, r.cut);
  return r;
}

double angle_difference_deg(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * kPi)) * kRadToDeg;
}

// The final cut's centre of mass over the flight frames (take-off to landing, both included).
struct FlightTrace {
  std::vector<double> t;
  std::vector<Vec3> com;
};

FlightTrace flight_of(const SampledPrimitive& c, std::span<const KeyTime> k) {
  FlightTrace f;
  for (int i = 0; i < c.frames().frame_count; ++i) {
    const double t = c.frame_time(i);
    if (t < k[2].seconds - 1e-9 || t > k[3].seconds + 1e-9) continue;
    Pose p;
    c.pose(t, p);
    f.t.push_back(t);
    f.com.push_back(centre_of_mass(humanoid(), p));
  }
  return f;
}
FlightTrace flight_of(const Jumped& r) {
  return flight_of(*r.cut.clip, r.action()->output.key_times);
}

// The largest distance of the flight's centre of mass from the ballistic arc through its
// take-off and landing positions under 9.81 m/s^2 (m).
double arc_deviation(const FlightTrace& f) {
  const double T = f.t.back() - f.t.front();
  const Vec3 c0 = f.com.front(), c1 = f.com.back();
  const Vec3 v0 = (c1 - c0) / T + Vec3(0.0, 0.5 * kGravity * T, 0.0);
  double worst = 0.0;
  for (size_t i = 0; i < f.t.size(); ++i) {
    const double s = f.t[i] - f.t.front();
    const Vec3 arc = c0 + v0 * s - Vec3(0.0, 0.5 * kGravity * s * s, 0.0);
    worst = std::max(worst, glm::length(f.com[i] - arc));
  }
  return worst;
}

// The least-squares parabola y = a + b s + c s^2 through the flight's heights: its acceleration
// 2c (m/s^2) and the largest residual (m).
struct ParabolaFit {
  double acceleration = 0.0, residual = 0.0;
};

ParabolaFit fit_parabola(const FlightTrace& f) {
  // Normal equations of the 3-parameter fit, solved by Cramer's rule.
  double S[5] = {0, 0, 0, 0, 0}, Y[3] = {0, 0, 0};
  for (size_t i = 0; i < f.t.size(); ++i) {
    const double s = f.t[i] - f.t.front(), y = f.com[i].y;
    double p = 1.0;
    for (int k = 0; k < 5; ++k, p *= s) S[k] += p;
    Y[0] += y, Y[1] += y * s, Y[2] += y * s * s;
  }
  const auto det = [](double a, double b, double c, double d, double e, double f, double g,
                      double h, double i) {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  };
  const double D = det(S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]);
  const double a = det(Y[0], S[1], S[2], Y[1], S[2], S[3], Y[2], S[3], S[4]) / D;
  const double b = det(S[0], Y[0], S[2], S[1], Y[1], S[3], S[2], Y[2], S[4]) / D;
  const double c = det(S[0], S[1], Y[0], S[1], S[2], Y[1], S[2], S[3], Y[2]) / D;
  ParabolaFit out{2.0 * c, 0.0};
  for (size_t i = 0; i < f.t.size(); ++i) {
    const double s = f.t[i] - f.t.front();
    out.residual = std::max(out.residual, std::abs(f.com[i].y - (a + b * s + c * s * s)));
  }
  return out;
}

// The clearance the flight reached: its highest centre of mass above the higher end (m).
double clearance_of(const FlightTrace& f) {
  double top = -1e9;
  for (const Vec3& c : f.com) top = std::max(top, c.y);
  return top - std::max(f.com.front().y, f.com.back().y);
}

// What the frame rounding of the flight time allows the clearance to miss by: the arc's apex
// changes by about g T / 4 per second of flight time, the time by up to half a frame; and the
// highest sampled frame lies up to g (1/60 s)^2 / 2 = 1.4 mm below the apex.
double clearance_tolerance(const FlightTrace& f) {
  const double T = f.t.back() - f.t.front();
  return kGravity * T / 4.0 / 60.0 + 0.0015;
}

// The bounds for one jump: goals met, no skate, penetration, limit violations or pops;
// the flight on its arc; the actor standing at `to` at the end, on its surface.
void expect_jump(const Jumped& r, const ActorFrame& to, double clearance, const std::string& what) {
  SCOPED_TRACE(what);
  const quality::Metrics& q = r.metrics;
  ASSERT_TRUE(q.goal_error_mm && q.goal_error_deg);
  EXPECT_LT(*q.goal_error_mm, 20.0);
  EXPECT_LT(*q.goal_error_deg, 2.0);
  for (const quality::GoalResult& g : q.goals) EXPECT_TRUE(g.met) << g.name;
  EXPECT_LT(q.skate_mm, 1.0);
  EXPECT_LT(q.penetration_mm, 5.0);
  EXPECT_LT(q.float_mm, 2.0);
  EXPECT_EQ(q.limit_violations, 0);
  EXPECT_LT(q.pop_ratio, 2.0) << q.pop.handle << " frame " << q.pop.frame;
  EXPECT_TRUE(r.cut.engine.unsolved_frames.empty());
  const FlightTrace f = flight_of(r);
  EXPECT_LT(arc_deviation(f), 0.01);
  const ParabolaFit fit = fit_parabola(f);
  EXPECT_NEAR(fit.acceleration, -kGravity, 0.3);
  EXPECT_LT(fit.residual, 0.005);
  EXPECT_NEAR(clearance_of(f), clearance, clearance_tolerance(f));
  Pose last;
  r.cut.clip->pose(r.cut.clip->interval().end, last);
  const ActorFrame end = frame_of_pose(last, to.origin.y);
  EXPECT_LT(glm::length(end.origin - to.origin), 0.03);
  EXPECT_LT(angle_difference_deg(end.facing, to.facing), 3.0);
  EXPECT_NEAR(handle_position(humanoid(), last, humanoid().handle("L_Foot.ball")).y,
              to.origin.y + 0.02, 0.002);
}

std::string triple(const Vec3& v) {
  return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

TEST(JumpModel, FindingsOneInvalidInputAtATime) {
  const MotionModelEntry& e = motion_model_entry("jump");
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
  EXPECT_EQ(findings({set("landing", "0,0,1.8")}),
            "error: parameter 'landing' = 0,0,1.8 is outside its legal range x -0.8..0.8, y "
            "-0.5..0.5, z -0.6..1.6 m\n");
  EXPECT_EQ(findings({set("landing", "0,0.7,0.5")}),
            "error: parameter 'landing' = 0,0.7,0.5 is outside its legal range x -0.8..0.8, y "
            "-0.5..0.5, z -0.6..1.6 m\n");
  EXPECT_EQ(findings({set("landing", "0.8,0,1.5")}),
            "error: parameter 'landing' = 0.8,0,1.5 is 1.7 m away on the floor; expected "
            "at most 1.6 m (a standing jump)\n");
  EXPECT_EQ(findings({set("height", "0.1")}),
            "error: parameter 'height' = 0.1 is outside its legal range 0.15..0.6 m\n");
  EXPECT_EQ(findings({set("height", "0.8")}),
            "error: parameter 'height' = 0.8 is outside its legal range 0.15..0.6 m\n");
  EXPECT_EQ(findings({set("turn", "120")}),
            "note: parameter 'turn' = 120 is outside its legal range -90..90 deg; clamped to 90\n");
  EXPECT_EQ(findings({set("landin", "0,0,1")}),
            "error: motion model 'jump' has no parameter 'landin', did you mean 'landing'?\n");
  EXPECT_EQ(findings({set("turn", "10"), set("turn", "20")}),
            "error: parameter 'turn' is set twice\n");
  EXPECT_THROW(parse_value(*find_decl(e.parameters, "landing"), "0.2,0", humanoid()), Error);
  EXPECT_THROW(parse_value(*find_decl(e.parameters, "height"), "high", humanoid()), Error);
  // execute refuses what validate finds, before any work.
  const script::ActorModel a{"a", &humanoid(), {}, std::nullopt};
  const ActionInputs bad{.model = &humanoid(),
                         .style = s.get(),
                         .settings = {set("height", "0.8")},
                         .start = script::action_start(a, {}),
                         .world = &world};
  EXPECT_THROW(m->execute(bad), Error);
}

struct Case {
  Vec3 landing;
  double turn = 0.0;    // degrees
  double height = 0.0;  // m; 0: the style's default
};

// Forward, sideways, back, diagonal and in place, turning either way, low to high: each style.
const Case kSweep[] = {
    {{0.0, 0.0, 0.0}},
    {{0.0, 0.0, 0.5}, 0.0, 0.15},
    {{0.0, 0.0, 1.0}, 0.0, 0.3},
    {{0.0, 0.0, 1.5}, 0.0, 0.6},
    {{0.7, 0.0, 0.0}, 0.0, 0.2},
    {{-0.7, 0.0, 0.2}, -30.0, 0.3},
    {{0.0, 0.0, -0.6}, 0.0, 0.25},
    {{0.5, 0.0, 0.9}, 45.0},
    {{-0.8, 0.0, 1.0}, -90.0, 0.4},
    {{0.0, 0.0, 0.0}, 90.0, 0.35},
    {{0.0, 0.0, 0.3}, -90.0, 0.15},
    {{0.8, 0.0, -0.4}, 60.0, 0.5},
};

TEST(JumpModel, SweepsLandingsTurnsAndHeightsInEveryStyle) {
  const ActorFrame start{{1.0, 0.0, -2.0}, 0.5};  // anywhere: the jump is in the actor's frame
  int count = 0;
  for (const std::string& style : library().style_names("jump")) {
    for (const Case& c : kSweep) {
      std::vector<ParameterSetting> settings = {set("landing", triple(c.landing)),
                                                set("turn", format_number(c.turn))};
      if (c.height > 0.0) settings.push_back(set("height", format_number(c.height)));
      const Jumped r = jump(style, settings, start);
      const double h = bound(r.action()->output.parameters, "height").value.number;
      const ActorFrame to{start.to_world(c.landing), start.facing + c.turn * kDegToRad};
      expect_jump(r, to, h, style + " " + triple(c.landing) + " turn " + format_number(c.turn));
      for (const std::string& x : r.action()->output.reports) ADD_FAILURE() << x;
      ++count;
    }
  }
  EXPECT_EQ(count, 2 * 12);
}

TEST(JumpModel, UpOntoAndDownOffAPlatform) {
  for (const std::string& style : library().style_names("jump")) {
    // Up: the landing 0.2-0.5 m above the floor; the plants there, measured from it.
    for (const Vec3& d : {Vec3(0.0, 0.3, 0.7), Vec3(0.3, 0.5, 0.6), Vec3(-0.4, 0.2, 1.0)}) {
      const Jumped r = jump(style, {set("landing", triple(d)), set("height", "0.25")});
      expect_jump(r, {d, 0.0}, 0.25, style + " up " + triple(d));
    }
    // Down: the actor starts on a 0.4 m platform, its plants there until take-off.
    for (const Vec3& d : {Vec3(0.0, -0.4, 0.8), Vec3(0.3, -0.4, 0.5)}) {
      const ActorFrame top{{0.0, 0.4, 0.0}, 0.0};
      const Jumped r = jump(style, {set("landing", triple(d)), set("turn", "45")}, top);
      const double h = bound(r.action()->output.parameters, "height").value.number;
      expect_jump(r, {top.to_world(d), 45.0 * kDegToRad}, h, style + " down " + triple(d));
      const quality::ActorMeasureInputs in = quality::actor_measure_inputs(r.actor, r.state, r.cut);
      for (const quality::Plant& p : in.plants)
        EXPECT_NEAR(p.surface, p.first_frame == 0 ? 0.4 : 0.0, 1e-9) << p.handle;
    }
  }
}

// Thesis 8.1.2's scary jump: over a 1 m gap between the take-off ledge (in front of the toes) and
// the landing ledge (behind the heels), the feet above the gap the whole way across.
TEST(JumpModel, OverAOneMetreGap) {
  const CharacterModel& m = humanoid();
  for (const std::string& style : library().style_names("jump")) {
    const Jumped r = jump(style, {set("landing", "0,0,1.3"), set("height", "0.3")});
    expect_jump(r, {{0.0, 0.0, 1.3}, 0.0}, 0.3, style + " gap");
    const std::vector<KeyTime>& k = r.action()->output.key_times;
    const SampledPrimitive& c = *r.cut.clip;
    double near_edge = -1e9, far_edge = 1e9, lowest_over_gap = 1e9;
    std::vector<Vec3> soles;  // per frame, the feet's box corners in the world
    for (int i = 0; i < c.frames().frame_count; ++i) {
      const double t = c.frame_time(i);
      Pose p;
      c.pose(t, p);
      std::vector<Transform> w(size_t(m.bodypart_count()));
      world_transforms(m, p, w);
      for (const char* name : {"L_Foot", "R_Foot", "L_Toes", "R_Toes"}) {
        const int b = m.find_bodypart(name);
        const Shape& s = m.bodypart(b).shape;
        for (double z : {-0.5, 0.5}) {
          const Vec3 at =
              w[size_t(b)].apply(s.centre + Vec3(0.0, -0.5 * s.extent.y, z * s.extent.z));
          if (t <= k[2].seconds + 1e-9) near_edge = std::max(near_edge, at.z);
          if (t >= k[3].seconds - 1e-9) far_edge = std::min(far_edge, at.z);
          soles.push_back(at);
        }
      }
    }
    EXPECT_GE(far_edge - near_edge, 1.0) << style;
    for (const Vec3& at : soles) {
      if (at.z > near_edge && at.z < near_edge + 1.0)
        lowest_over_gap = std::min(lowest_over_gap, at.y);
    }
    EXPECT_GT(lowest_over_gap, 0.0) << style;
  }
}

TEST(JumpModel, AStyleSwapKeepsTheExplicitParametersAndTheGoals) {
  const std::vector<ParameterSetting> settings = {set("landing", "0.4,0,0.9"), set("turn", "-40"),
                                                  set("height", "0.35")};
  std::vector<int> frames;
  for (const std::string& style : library().style_names("jump")) {
    const Jumped r = jump(style, settings);
    expect_jump(r, {{0.4, 0.0, 0.9}, -40.0 * kDegToRad}, 0.35, style);
    const std::vector<BoundParameter>& p = r.action()->output.parameters;
    EXPECT_EQ(bound(p, "landing").value.vector, Vec3(0.4, 0.0, 0.9));
    EXPECT_EQ(bound(p, "landing").source, ValueSource::kExplicit);
    EXPECT_EQ(bound(p, "turn").value.number, -40.0);
    EXPECT_EQ(bound(p, "height").value.number, 0.35);
    frames.push_back(r.cut.clip->frames().frame_count);
  }
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_GT(frames[0], frames[1]);  // the broad jump takes longer than the hop
}

TEST(JumpModel, TheFlightTimeFollowsTheClearance) {
  // A higher jump stays longer in the air, by the ballistic law (the flight on whole frames).
  double previous = 0.0;
  for (double h : {0.15, 0.3, 0.45, 0.6}) {
    const Jumped r = jump("default", {set("landing", "0,0,0.8"), set("height", format_number(h))});
    const FlightTrace f = flight_of(r);
    const double T = f.t.back() - f.t.front();
    const double y0 = f.com.front().y, y1 = f.com.back().y;
    EXPECT_NEAR(T, flight_seconds(y0, y1, std::max(y0, y1) + h), 0.5 / 30.0 + 1e-9) << h;
    EXPECT_GT(T, previous);
    previous = T;
  }
  EXPECT_NEAR(flight_seconds(0.0, 0.0, 0.5), 2.0 * std::sqrt(1.0 / kGravity), 1e-12);
  EXPECT_NEAR(apex_of_flight(0.0, 0.0, 2.0 * std::sqrt(1.0 / kGravity)), 0.5, 1e-12);
  EXPECT_NEAR(apex_of_flight(1.0, 0.0, 0.1), 1.0, 1e-12);  // falling from the start: no rise
}

TEST(JumpModel, TheSameJumpTwiceIsIdentical) {
  const std::vector<ParameterSetting> settings = {set("landing", "-0.3,0.2,0.8"),
                                                  set("turn", "30")};
  const Jumped a = jump("hop", settings), b = jump("hop", settings);
  ASSERT_EQ(a.cut.clip->frames().root.size(), b.cut.clip->frames().root.size());
  EXPECT_EQ(a.cut.clip->frames().root, b.cut.clip->frames().root);
  EXPECT_EQ(a.cut.clip->frames().rotations, b.cut.clip->frames().rotations);
}

// Jumps segued into and out of the other models by the director (thesis 6.1): every goal met,
// each action's span within the bounds, every flight on its arc.
TEST(JumpModel, SeguedIntoAndOutOfOtherModels) {
  script::Script hop_script = script::test::script_of({"reach target=0.3,1.2,0.5"});
  add_action(hop_script, script::action_words("jump landing=0.5,0,0.5 turn=45", "hop"));
  add_action(hop_script, script::action_words("check-watch"));
  add_action(hop_script, script::action_words("jump landing=0,0,-0.5 height=0.2"));
  const script::Script scripts[] = {
      script::test::script_of({"foot-shuffle displacement=0,0,0.3",
                               "jump landing=0,0,1.3 height=0.3", "peer target=0,0.5,3",
                               "reach target=0.3,1.2,0.5"}),
      hop_script};
  for (const script::Script& s : scripts) {
    const script::test::Directed d = script::test::direct_script(s);
    ASSERT_EQ(d.state.performance.actions.size(), 4u);
    for (const quality::GoalResult& g : d.metrics.goals) EXPECT_TRUE(g.met) << g.name;
    for (const script::PerformedAction& a : d.state.performance.actions) {
      const std::string what = a.entry->name + " at " + format_number(a.window.start) + " s";
      const quality::ActorMeasureInputs part = quality::slice_measure_inputs(d.inputs, a.window);
      const quality::Metrics m = quality::measure_motion(part.motion, part.plants, part.goals);
      EXPECT_LT(m.skate_mm, 1.0) << what;
      EXPECT_LT(m.penetration_mm, 5.0) << what;
      EXPECT_EQ(m.limit_violations, 0) << what;
      EXPECT_LT(m.pop_ratio, 2.0) << what << " " << m.pop.handle;
      if (a.entry->name == "jump") {
        EXPECT_LT(arc_deviation(flight_of(*d.state.final_cut->clip, a.output.key_times)), 0.01)
            << what;
      }
    }
    EXPECT_LT(d.metrics.pop_ratio, 2.0);
  }
}

// Up onto a 0.3 m platform and back down through the director: the second jump takes off from
// where the first left the feet (its own reading of the surface, whatever the actor's frame
// says), its plants on the platform until take-off.
TEST(JumpModel, UpOntoAPlatformAndBackDown) {
  const script::test::Directed d = script::test::direct_script(
      {"jump landing=0,0.3,0.6 height=0.25", "jump landing=0,-0.3,0.6 turn=90"});
  ASSERT_EQ(d.state.performance.actions.size(), 2u);
  for (const quality::GoalResult& g : d.metrics.goals) EXPECT_TRUE(g.met) << g.name;
  EXPECT_LT(d.metrics.skate_mm, 1.0);
  EXPECT_LT(d.metrics.penetration_mm, 5.0);
  EXPECT_LT(d.metrics.float_mm, 2.0);
  EXPECT_EQ(d.metrics.limit_violations, 0);
  EXPECT_LT(d.metrics.pop_ratio, 2.0);
  int raised = 0;
  for (const quality::Plant& p : d.inputs.plants)
    raised += std::abs(p.surface - 0.3) < 1e-6 ? 1 : 0;
  EXPECT_EQ(raised, 4);  // heel and ball of each foot, one plant each on the platform
  for (const script::PerformedAction& a : d.state.performance.actions)
    EXPECT_LT(arc_deviation(flight_of(*d.state.final_cut->clip, a.output.key_times)), 0.01);
  Pose last;
  d.state.final_cut->clip->pose(d.state.final_cut->clip->interval().end, last);
  EXPECT_NEAR(handle_position(humanoid(), last, humanoid().handle("L_Foot.ball")).y, 0.02, 0.002);
  EXPECT_NEAR(last.root.z, 1.2, 0.05);
}

}  // namespace
}  // namespace shaker::motion
