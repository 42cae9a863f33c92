// peer through the whole pipeline: validation findings one invalid input at a time, then gaze
// targets swept over every style's azimuth/elevation range and beyond it, measured by the quality
// metrics and by the gaze itself (Head.eyes +Z against the direction to the target), a style swap,
// a rigid-body target read through the world view, the hold, and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "quality/action_metrics.h"
#include "script/actor.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "style/canonical_time.h"

namespace shaker::motion {
namespace {

StyleLibrary& library() {
  static StyleLibrary styles(std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid());
  return styles;
}

ParameterSetting set(const std::string& name, const std::string& text) {
  const ParameterDecl* d = find_decl(motion_model_entry("peer").parameters, name);
  if (!d) return {name, {}};
  return {name, parse_value(*d, text, humanoid())};
}

std::string point(const Vec3& p) {
  return format_number(p.x) + "," + format_number(p.y) + "," + format_number(p.z);
}

// A world with one rigid body, a ball on the floor ahead and to the left.
class BallWorld final : public WorldView {
 public:
  std::optional<Vec3> actor_handle(std::string_view, std::string_view, double) const override {
    return std::nullopt;
  }
  std::optional<Vec3> rigid_body(std::string_view body, double) const override {
    if (body == "ball") return Vec3(0.8, 0.1, 1.2);
    return std::nullopt;
  }
  std::vector<std::string> actor_names() const override { return {}; }
  std::vector<std::string> rigid_body_names() const override { return {"ball"}; }
};

struct Peered {
  script::ActorState state;
  script::FinalCut cut;
  quality::Metrics metrics;
};

Peered peer(const std::string& style, std::vector<ParameterSetting> settings,
            const WorldView& world = EmptyWorld()) {
  const script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  Peered r;
  script::perform(actor, r.state, {"peer", style, std::move(settings)}, library(), world);
  r.cut = script::solve_final_cut(actor, r.state);
  r.metrics = quality::measure_actor(actor, r.state, r.cut);
  return r;
}

// The angle between the eyes' gaze (+Z of the Head) and the direction to `target`, degrees.
double gaze_error_deg(const Pose& p, const Vec3& target) {
  const CharacterModel& m = humanoid();
  std::vector<Transform> w(size_t(m.bodypart_count()));
  world_transforms(m, p, w);
  const Handle& eyes = m.handle("Head.eyes");
  const Vec3 from = w[eyes.bodypart].apply(eyes.point);
  const Vec3 axis = w[eyes.bodypart].rotation * Vec3(0, 0, 1);
  return std::acos(std::clamp(glm::dot(axis, glm::normalize(target - from)), -1.0, 1.0)) *
         kRadToDeg;
}

// The bounds, and the gaze within 3 degrees of the goal's target at every frame of the
// hold (look .. away).
void expect_quality(const Peered& r, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(r.metrics.goal_error_deg.has_value());
  EXPECT_LT(*r.metrics.goal_error_deg, 3.0);
  EXPECT_LT(r.metrics.skate_mm, 1.0);
  EXPECT_LT(r.metrics.penetration_mm, 5.0);
  EXPECT_EQ(r.metrics.limit_violations, 0);
  EXPECT_EQ(r.metrics.com_outside_frames, 0);
  EXPECT_LT(r.metrics.pop_ratio, 2.0);
  EXPECT_TRUE(r.cut.engine.unsolved_frames.empty());
  const MotionModelOutput& out = r.state.actions[0].output;
  const Vec3 target = out.goals.at(0).target;
  for (double t = out.key_times[1].seconds; t <= out.key_times[2].seconds + 1e-9; t += 1.0 / 30) {
    Pose p;
    r.cut.clip->pose(t, p);
    EXPECT_LT(gaze_error_deg(p, target), 3.0) << t;
  }
}

TEST(PeerModel, FindingsOneInvalidInputAtATime) {
  const MotionModelEntry& e = motion_model_entry("peer");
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
  EXPECT_EQ(findings({set("target", "bob:Head.eyes")}),
            "error: parameter 'target': no actor handle 'bob:Head.eyes' in the world\n");
  EXPECT_EQ(findings({set("target", "body:ball")}),
            "error: parameter 'target': no rigid body 'ball' in the world\n");
  EXPECT_EQ(findings({set("target", "0,1.75,0.1")}),
            "error: parameter 'target' is 54 mm from the eyes; expected at least 250 mm (a "
            "direction to look along)\n");
  EXPECT_EQ(findings({set("target", "0,60,2")}),
            "note: parameter 'target' = 0,60,2 is outside its legal range x -50..50, y -1..50, z "
            "-50..50 m; clamped to 0,50,2\n");
  EXPECT_EQ(findings({set("hold-duration", "11")}),
            "note: parameter 'hold-duration' = 11 is outside its legal range 0..10 s; clamped to "
            "10\n");
  EXPECT_EQ(findings({set("taget", "1,1,1")}),
            "error: motion model 'peer' has no parameter 'taget', did you mean 'target'?\n");
  EXPECT_EQ(findings({set("target", "1,1,1"), set("target", "1,1,2")}),
            "error: parameter 'target' is set twice\n");
}

// Gaze directions seen from the eyes at rest, `distance` metres away, as a target point.
Vec3 gaze_target(double azimuth_deg, double elevation_deg, double distance) {
  const double a = azimuth_deg * kDegToRad, e = elevation_deg * kDegToRad;
  return Vec3(0.0, 1.7, 0.08) +
         distance * Vec3(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e));
}

TEST(PeerModel, SweepsGazeDirectionsWithinAndBeyondTheRangeInEveryStyle) {
  int count = 0, clamped = 0;
  for (const std::string& style : library().style_names("peer")) {
    // The lattice spans azimuth -90..90 and elevation -70..40 degrees in every style; 120, -150,
    // 60 and -85 lie beyond it.
    for (double az : {-150.0, -90.0, -60.0, -20.0, 0.0, 35.0, 70.0, 90.0, 120.0}) {
      for (double el : {-85.0, -70.0, -45.0, -10.0, 0.0, 25.0, 40.0, 60.0}) {
        const double distance = (count % 2) ? 1.2 : 3.5;
        const Vec3 t = gaze_target(az, el, distance);
        const Peered r = peer(style, {set("target", point(t))});
        const std::string what = style + " az " + format_number(az) + " el " + format_number(el);
        expect_quality(r, what);
        const MotionModelOutput& out = r.state.actions[0].output;
        const bool beyond = std::abs(az) > 90.0 || el > 40.0 || el < -70.0;
        if (beyond) {
          const std::string expected = "is beyond the gaze range of style '" + style +
                                       "' (azimuth -90..90, elevation -70..40 degrees)";
          EXPECT_TRUE(std::any_of(
              out.reports.begin(), out.reports.end(),
              [&](const std::string& x) { return x.find(expected) != std::string::npos; }))
              << what;
          ++clamped;
        } else {
          EXPECT_TRUE(out.reports.empty()) << what << ": " << out.reports[0];
          EXPECT_LT(glm::length(out.goals[0].target - t), 1e-3) << what;
        }
        ++count;
      }
    }
  }
  EXPECT_EQ(count, 3 * 9 * 8);
  EXPECT_EQ(clamped, 3 * (9 * 8 - 7 * 6));
}

TEST(PeerModel, AStyleSwapKeepsTheExplicitParameters) {
  const std::vector<ParameterSetting> settings = {set("target", "-1,2.2,1.5"),
                                                  set("hold-duration", "0.6")};
  std::vector<int> frames;
  for (const std::string& style : library().style_names("peer")) {
    const Peered r = peer(style, settings);
    expect_quality(r, style);
    const std::vector<BoundParameter>& p = r.state.actions[0].output.parameters;
    EXPECT_EQ(bound(p, "target").value.target.point, Vec3(-1.0, 2.2, 1.5));
    EXPECT_EQ(bound(p, "target").source, ValueSource::kExplicit);
    EXPECT_EQ(bound(p, "hold-duration").value.number, 0.6);
    const std::vector<KeyTime>& k = r.state.actions[0].output.key_times;
    EXPECT_NEAR(k[2].seconds - k[1].seconds, 0.6, 1.0 / 30 + 1e-9);  // snapped to a frame
    frames.push_back(r.cut.clip->frames().frame_count);
  }
  // default, fast, stealthy: different paces.
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_LT(frames[1], frames[0]);
  EXPECT_GT(frames[2], frames[0]);
}

TEST(PeerModel, LooksAtARigidBodyThroughTheWorldView) {
  const BallWorld world;
  const Peered r = peer("default", {set("target", "body:ball")}, world);
  expect_quality(r, "ball");
  EXPECT_EQ(r.state.actions[0].output.goals[0].target, Vec3(0.8, 0.1, 1.2));
}

TEST(PeerModel, TheDefaultLooksStraightAheadAndHoldsAsTheBaseMotionsDo) {
  const Peered r = peer("default", {});
  expect_quality(r, "default");
  const std::vector<BoundParameter>& p = r.state.actions[0].output.parameters;
  const Vec3 ahead = bound(p, "target").value.target.point;
  EXPECT_NEAR(ahead.x, 0.0, 1e-9);
  EXPECT_NEAR(ahead.y, 1.7, 1e-3);
  EXPECT_GT(ahead.z, 1.0);
  EXPECT_EQ(bound(p, "hold-duration").value.number, 1.0);  // the base motions' look -> away
}

TEST(PeerModel, HoldDurationStretchesTheHold) {
  for (double hold : {0.0, 0.5, 2.5}) {
    const Peered r =
        peer("fast", {set("target", "1,1.2,1"), set("hold-duration", format_number(hold))});
    expect_quality(r, "hold " + format_number(hold));
    const std::vector<KeyTime>& k = r.state.actions[0].output.key_times;
    EXPECT_NEAR(k[2].seconds - k[1].seconds, std::max(hold, 1.0 / 30), 1.0 / 30 + 1e-9);
  }
}

TEST(PeerModel, DeclaresNoParameterUnderTheScriptsReservedNames) {
  // The segues' transition controls are parameters of the action they lead into (issue 11).
  for (const char* reserved :
       {"transition-duration", "transition-geometry", "transition-resolve", "enter-offset",
        "exit-offset", "pause", "start-position", "start-facing"}) {
    EXPECT_EQ(find_decl(motion_model_entry("peer").parameters, reserved), nullptr) << reserved;
  }
}

TEST(PeerModel, Deterministic) {
  const std::vector<ParameterSetting> s = {set("target", "2,0.5,1")};
  const Peered a = peer("stealthy", s), b = peer("stealthy", s);
  EXPECT_EQ(a.cut.clip->frames().rotations, b.cut.clip->frames().rotations);
  EXPECT_EQ(a.cut.clip->frames().root, b.cut.clip->frames().root);
}

}  // namespace
}  // namespace shaker::motion
