// flinch: the recoil's goal met and the final-cut within the quality bounds; the head and trunk
// turned away from the side a hit comes from (none for a hit from ahead), by 40° sin(azimuth);
// the hold; a `from` naming a body the world lacks refused with the closest name.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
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
  return {name,
          parse_value(*find_decl(motion_model_entry("flinch").parameters, name), text, humanoid())};
}

struct Flinched {
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  script::ActorState state;
  const MotionModelOutput& output() const { return state.actions[0].output; }
};

Flinched perform(std::vector<ParameterSetting> settings) {
  const EmptyWorld world;
  Flinched r;
  script::perform(r.actor, r.state, {"flinch", "default", std::move(settings)}, library(), world);
  return r;
}

// The eyes' heading (degrees, + to the actor's left) at recoil.
double eyes_heading_deg(const Flinched& r) {
  const Handle& eyes = humanoid().handle("Head.eyes");
  Pose p;
  r.output().motion->pose(r.output().key_times[1].seconds, p);
  std::vector<Transform> w(size_t(humanoid().bodypart_count()));
  world_transforms(humanoid(), p, w);
  const Vec3 f = w[size_t(eyes.bodypart)].rotation * Vec3(0.0, 0.0, 1.0);
  return std::atan2(f.x, f.z) * kRadToDeg;
}

TEST(FlinchModel, TurnsAwayFromTheHitsSide) {
  const double ahead = eyes_heading_deg(perform({set("from", "0,1.6,3")}));
  const double style = eyes_heading_deg(perform({}));
  EXPECT_NEAR(ahead, style, 0.5);
  // From the left (azimuth 90): the face turns 40 degrees to the right; from 45 degrees to the
  // right, 28 degrees to the left — within 5 degrees: the eyes are aimed at a point 1.5 m along
  // the turned line, and they move as the trunk turns (37 and 24 degrees measured).
  EXPECT_NEAR(eyes_heading_deg(perform({set("from", "3,1.6,0.08")})) - style, -40.0, 5.0);
  EXPECT_NEAR(eyes_heading_deg(perform({set("from", "-2,1.6,2.08")})) - style,
              40.0 * std::sin(45.0 * kDegToRad), 5.0);
}

TEST(FlinchModel, MeetsItsGoalsWithinTheQualityBounds) {
  for (const char* from : {"0,1.6,3", "3,1.5,0.5", "-2,1.5,1", "0,1,-3"}) {
    for (const char* hold : {"0", "0.25", "1"}) {
      SCOPED_TRACE(std::string(from) + " hold " + hold);
      Flinched r = perform({set("from", from), set("hold-duration", hold)});
      const std::vector<KeyTime>& k = r.output().key_times;
      EXPECT_NEAR(k[2].seconds - k[1].seconds, std::stod(hold), 1.0 / 30.0 + 1e-9);
      const script::FinalCut cut = script::solve_final_cut(r.actor, r.state);
      const quality::Metrics q = quality::measure_actor(r.actor, r.state, cut);
      ASSERT_EQ(q.goals.size(), 2u);
      for (const quality::GoalResult& g : q.goals) EXPECT_TRUE(g.met) << g.name;
      EXPECT_LT(q.skate_mm, 0.1);
      EXPECT_LT(q.penetration_mm, 1.0);
      EXPECT_EQ(q.limit_violations, 0);
      EXPECT_LT(q.pop_ratio, 2.0) << q.pop.handle << " frame " << q.pop.frame;
    }
  }
}

TEST(FlinchModel, AFromTheWorldLacksIsRefused) {
  try {
    perform({set("from", "body:bal")});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no rigid body 'bal' in the world"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace shaker::motion

#include "../script/director_fixture.h"

namespace shaker::motion {
namespace {

// Segued through the director: picking up (a reach), throwing, being hit, catching — every goal
// met, the feet planted. The throw leaves the root turned against its planted feet; the flinch
// keys the feet on their plants, so its aim holds after it (7.7 degrees off before it did).
TEST(ThrowCatchFlinch, SeguedThroughTheDirector) {
  for (const std::vector<std::string>& actions :
       {std::vector<std::string>{"reach target=-0.3,0.9,0.4", "throw target=2,0,8",
                                 "flinch from=3,1.5,1"},
        std::vector<std::string>{"throw target=-3,0,6 arc=0.2", "flinch", "throw target=0,1,5"}}) {
    const script::test::Directed d = script::test::direct_script(actions);
    for (const quality::GoalResult& g : d.metrics.goals) EXPECT_TRUE(g.met) << g.name;
    EXPECT_LT(d.metrics.skate_mm, 0.1);
    EXPECT_EQ(d.metrics.limit_violations, 0);
    EXPECT_LT(script::test::transition_boundary_pop(d), 12.0);
  }
}

}  // namespace
}  // namespace shaker::motion
