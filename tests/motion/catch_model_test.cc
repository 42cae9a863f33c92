// catch: against a test world whose ball flies a drag-free ballistic path (the scene will predict
// flights the same way), the catching palm meets the ball's predicted position at the grasp
// key-time within 3 cm — in the model's clip and in the final-cut — for flights from ahead, from
// either side and a lob; a flight out of reach, or too soon to get to, fails with
// motion::ActionFailed (the director's action-failed); bad input is an ordinary Error.
#include <gtest/gtest.h>

#include "core/error.h"
#include "motion/action_failed.h"
#include "motion/ballistic.h"
#include "motion/style_library.h"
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
  const ParameterDecl* d = find_decl(motion_model_entry("catch").parameters, name);
  if (!d) return {name, {}};
  return {name, parse_value(*d, text, humanoid())};
}

// One ball, `ball`, leaving `from` at time 0 with `velocity` and flying ballistically (held at
// `from` before), until it reaches the floor.
class BallisticWorld final : public WorldView {
 public:
  BallisticWorld(const Vec3& from, const Vec3& velocity) : from_(from), velocity_(velocity) {}
  std::optional<Vec3> actor_handle(std::string_view, std::string_view, double) const override {
    return std::nullopt;
  }
  std::optional<Vec3> rigid_body(std::string_view body, double t) const override {
    if (body != "ball") return std::nullopt;
    if (t <= 0.0) return from_;
    const Vec3 p = ballistic_position(from_, velocity_, t);
    return p.y < 0.0 ? Vec3(p.x, 0.0, p.z) : p;
  }
  std::vector<std::string> actor_names() const override { return {}; }
  std::vector<std::string> rigid_body_names() const override { return {"ball"}; }

 private:
  Vec3 from_, velocity_;
};

// The flight that leaves `from` and passes `through` after `seconds`.
BallisticWorld flight(const Vec3& from, const Vec3& through, double seconds) {
  const Vec3 v = (through - from - Vec3(0.0, -0.5 * kGravity * seconds * seconds, 0.0)) / seconds;
  return BallisticWorld(from, v);
}

struct Caught {
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  script::ActorState state;
  const MotionModelOutput& output() const { return state.actions[0].output; }
};

Caught perform(const WorldView& world, std::vector<ParameterSetting> settings) {
  Caught r;
  script::perform(r.actor, r.state, {"catch", "default", std::move(settings)}, library(), world);
  return r;
}

Vec3 palm_at(const Clip& clip, const std::string& palm, double t) {
  Pose p;
  clip.pose(t, p);
  return handle_position(humanoid(), p, humanoid().handle(palm));
}

struct Throw {
  const char* name;
  Vec3 from, through;
  double seconds;
  const char* hand;  // the hand expected to catch
};

TEST(CatchModel, ThePalmMeetsTheBallAtGrasp) {
  const Throw throws[] = {
      {"from ahead, to the right", {-0.3, 1.6, 7.0}, {-0.35, 1.1, 0.4}, 1.0, "R_Hand.palm"},
      {"from ahead, to the left", {0.5, 1.8, 6.0}, {0.35, 1.2, 0.45}, 0.9, "L_Hand.palm"},
      {"from the right side", {-5.0, 1.5, 1.0}, {-0.4, 1.0, 0.4}, 0.8, "R_Hand.palm"},
      {"a lob from ahead", {0.0, 1.5, 5.0}, {-0.3, 1.5, 0.5}, 1.6, "R_Hand.palm"},
  };
  double worst = 0.0, worst_cut = 0.0;
  for (const Throw& th : throws) {
    SCOPED_TRACE(th.name);
    const BallisticWorld world = flight(th.from, th.through, th.seconds);
    Caught r = perform(world, {set("object", "body:ball")});
    ASSERT_TRUE(r.output().grasp.has_value());
    const GraspPlan& g = *r.output().grasp;
    EXPECT_EQ(g.key_time, "grasp");
    EXPECT_EQ(g.object, "ball");
    EXPECT_EQ(g.hand, th.hand);
    EXPECT_EQ(g.time, r.output().key_times[1].seconds);
    const Vec3 ball = *world.rigid_body("ball", g.time);
    EXPECT_LT(glm::length(g.position - ball), 1e-9);
    const double miss = glm::length(palm_at(*r.output().motion, g.hand, g.time) - ball);
    EXPECT_LT(miss, 0.03);
    // The first frame in reach: a frame earlier the ball is outside the hand's reach, or the
    // hand could not be there (before the ball is within 1 m of the actor's origin, nothing).
    EXPECT_GT(g.time, 0.0);
    EXPECT_LE(g.time, th.seconds + 1e-9);
    const script::FinalCut cut = script::solve_final_cut(r.actor, r.state);
    const double cut_miss = glm::length(palm_at(*cut.clip, g.hand, g.time) - ball);
    EXPECT_LT(cut_miss, 0.03);
    const quality::Metrics q = quality::measure_actor(r.actor, r.state, cut);
    for (const quality::GoalResult& goal : q.goals) EXPECT_TRUE(goal.met) << goal.name;
    EXPECT_LT(q.skate_mm, 0.1);
    EXPECT_EQ(q.limit_violations, 0);
    worst = std::max(worst, miss);
    worst_cut = std::max(worst_cut, cut_miss);
    std::printf(
        "catch %s: grasp at %.3f s, palm %.1f mm from the ball (final-cut %.1f mm), pop "
        "%.2f\n",
        th.name, g.time, 1000.0 * miss, 1000.0 * cut_miss, q.pop_ratio);
  }
}

std::string failure(const WorldView& world, std::vector<ParameterSetting> settings,
                    bool* action_failed) {
  *action_failed = false;
  try {
    perform(world, std::move(settings));
  } catch (const ActionFailed& e) {
    *action_failed = true;
    EXPECT_EQ(e.model(), "catch");
    return e.what();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CatchModel, AFlightOutOfReachFails) {
  bool failed = false;
  // Three metres to the actor's left all the way.
  const std::string wide =
      failure(flight({3.0, 1.5, 6.0}, {3.0, 1.0, 0.0}, 1.0), {set("object", "body:ball")}, &failed);
  EXPECT_TRUE(failed) << wide;
  EXPECT_NE(wide.find("comes within no hand's reach in time over the next 4 s"), std::string::npos)
      << wide;
  EXPECT_NE(wide.find("the flight passes 2."), std::string::npos) << wide;
  // In reach, but a tenth of a second away: no reach gets there.
  const std::string soon = failure(flight({-0.3, 1.2, 1.5}, {-0.3, 1.1, 0.4}, 0.1),
                                   {set("object", "body:ball"), set("horizon", "0.2")}, &failed);
  EXPECT_TRUE(failed) << soon;
  // Only the left hand, for a ball on the right: out of its reach.
  const std::string left = failure(flight({-1.0, 1.5, 6.0}, {-1.0, 1.0, 0.3}, 1.0),
                                   {set("object", "body:ball"), set("hand", "left")}, &failed);
  EXPECT_TRUE(failed) << left;
  EXPECT_NE(left.find("the left hand reaches x -0."), std::string::npos) << left;
}

TEST(CatchModel, BadInputIsAnErrorNotAFailure) {
  const BallisticWorld world = flight({0.0, 1.5, 6.0}, {-0.3, 1.1, 0.4}, 1.0);
  bool failed = true;
  const std::string typo = failure(world, {set("object", "body:bal")}, &failed);
  EXPECT_FALSE(failed);
  EXPECT_NE(typo.find("did you mean 'ball'"), std::string::npos) << typo;
  const std::string none = failure(world, {}, &failed);
  EXPECT_FALSE(failed);
  EXPECT_NE(none.find("expected body:NAME"), std::string::npos) << none;
  const std::string point = failure(world, {set("object", "0,1,1")}, &failed);
  EXPECT_NE(point.find("expected body:NAME"), std::string::npos) << point;
}

}  // namespace
}  // namespace shaker::motion
