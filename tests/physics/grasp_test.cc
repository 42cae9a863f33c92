// Connections: a grasp holds the body on the palm exactly, a release sends it off with the hand's
// velocity and Bullet flies it ballistically, a hand-over passes it from one hand to another.
#include <gtest/gtest.h>

#include <cmath>

#include "physics_fixtures.h"

namespace shaker::physics {
namespace {

using namespace testing;

// A hand swinging on a circle of radius 0.5 m about (0, 1.2, 0) in the x-y plane, turning with
// it, at 4 rad/s.
constexpr double kOmega = 4.0, kRadius = 0.5;
Transform swing(double t) {
  const double a = kOmega * t;
  return {Vec3(kRadius * std::sin(a), 1.2 - kRadius * std::cos(a), 0.0),
          axis_angle(Vec3(0, 0, 1), a)};
}

const Transform kPalm{Vec3(0, -0.08, 0), identity_quat()};

PhysicsModel one_hand_and_ball() {
  PhysicsModel m;
  m.bodies.push_back(ball("ball1", 0.04, swing(0.0).apply(kPalm.translation), 0.15));
  m.actors.push_back({"hero", &hand_character()});
  return m;
}

TEST(PhysicsGrasp, AGraspHoldsTheBodyOnThePalmWithinAMillimetre) {
  PhysicsState s = build_world(one_hand_and_ball(), follow({swing}));
  grasp(s, {"ball1", "hero", "Body", kPalm});
  ASSERT_TRUE(holder(s, 0).has_value());
  double worst = 0.0;
  while (time(s) < 1.0) {
    step(s);
    const Vec3 palm = (swing(time(s)) * kPalm).translation;
    worst = std::max(worst, glm::length(body_state(s, 0).position - palm));
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(PhysicsGrasp, AReleasedBodyLeavesWithTheHandsVelocityAndFliesBallistically) {
  PhysicsState s = build_world(one_hand_and_ball(), follow({swing}));
  grasp(s, {"ball1", "hero", "Body", kPalm});
  run_to(s, 0.25);  // the hand rising, a = 1 rad
  const double t = time(s);
  release(s, "ball1");
  EXPECT_FALSE(holder(s, 0).has_value());
  // The palm's velocity on the circle of radius kRadius + 0.08.
  const double a = kOmega * t, r = kRadius + 0.08;
  const Vec3 v(r * kOmega * std::cos(a), r * kOmega * std::sin(a), 0.0);
  const BodyState b = body_state(s, 0);
  EXPECT_LT(glm::length(b.velocity - v), 0.02 * glm::length(v));
  EXPECT_NEAR(b.angular_velocity.z, kOmega, 0.02 * kOmega);
  // Landing: the centre reaches y = radius at the ballistic time, within 1 cm of the analytic x.
  const Vec3 p0 = b.position;
  const double g = 9.81, h = p0.y - 0.04;
  const double t_land = (v.y + std::sqrt(v.y * v.y + 2 * g * h)) / g;
  double landed_x = 1e9;
  while (time(s) < t + 3.0 && landed_x == 1e9) {
    step(s);
    if (body_state(s, 0).position.y <= 0.0405) landed_x = body_state(s, 0).position.x;
  }
  EXPECT_NEAR(landed_x, p0.x + v.x * t_land, 0.01);
}

TEST(PhysicsGrasp, AHandOverPassesTheBodyInOneSubstep) {
  PhysicsModel m = one_hand_and_ball();
  m.actors.push_back({"friend", &hand_character()});
  const auto still = [](double) { return Transform{Vec3(0.3, 1.0, 0), identity_quat()}; };
  PhysicsState s = build_world(m, follow({swing, still}));
  grasp(s, {"ball1", "hero", "Body", kPalm});
  run_to(s, 0.2);
  release(s, "ball1");
  grasp(s, {"ball1", "friend", "Body", kPalm});
  EXPECT_EQ(holder(s, 0)->first, 1);
  run_to(s, 0.6);
  EXPECT_LT(glm::length(body_state(s, 0).position - Vec3(0.3, 0.92, 0)), 1e-6);
}

TEST(PhysicsGrasp, AScheduleMakesTheConnectionsAtTheirSubsteps) {
  PhysicsState by_hand = build_world(one_hand_and_ball(), follow({swing}));
  run_to(by_hand, 0.1);
  grasp(by_hand, {"ball1", "hero", "Body", kPalm});
  run_to(by_hand, 0.25);
  release(by_hand, "ball1");
  run_to(by_hand, 1.0);
  PhysicsState scheduled = build_world(one_hand_and_ball(), follow({swing}));
  const Connection schedule[] = {{0.1, ConnectionKind::kGrasp, {"ball1", "hero", "Body", kPalm}},
                                 {0.25, ConnectionKind::kRelease, {"ball1", "", "", {}}}};
  for (int f = 1; f <= 30; ++f) advance_frame(scheduled, f / 30.0, schedule);
  EXPECT_EQ(body_state(scheduled, 0).position, body_state(by_hand, 0).position);
  EXPECT_EQ(body_state(scheduled, 0).velocity, body_state(by_hand, 0).velocity);
  const Connection late[] = {{std::nan(""), ConnectionKind::kRelease, {"ball1", "", "", {}}}};
  EXPECT_THROW(advance_frame(scheduled, 2.0, late), Error);
}

TEST(PhysicsGrasp, ThePalmsDistanceToABodysSurfaceIsMeasured) {
  PhysicsModel m;
  m.bodies.push_back(ball("ball1", 0.1, Vec3(0, 1, 0)));
  m.bodies.push_back(box("crate", Vec3(0.2, 0.4, 0.2), Vec3(1, 0.2, 0)));
  PhysicsState s = build_world(m);
  EXPECT_NEAR(surface_distance(s, 0, Vec3(0.3, 1, 0)), 0.2, 1e-6);
  EXPECT_NEAR(surface_distance(s, 1, Vec3(1, 0.5, 0)), 0.1, 1e-6);
  EXPECT_NEAR(surface_distance(s, 1, Vec3(1.15, 0.2, 0.05)), 0.05, 1e-6);
  EXPECT_LT(surface_distance(s, 0, Vec3(0, 1.05, 0)), 0.0);  // inside
  EXPECT_THROW(surface_distance(s, 2, Vec3(0.0)), Error);
}

TEST(PhysicsGrasp, TriggersSetVelocitiesAndApplyImpulses) {
  PhysicsModel m;
  m.gravity = Vec3(0.0);
  m.bodies.push_back(ball("ball1", 0.1, Vec3(0, 1, 0), 0.5));
  m.bodies.push_back(box("crate", Vec3(0.2), Vec3(1, 1, 0), 2.0));
  PhysicsState s = build_world(m);
  set_body_velocity(s, 0, Vec3(1, 0, 0), Vec3(0, 2, 0));
  apply_impulse(s, 1, Vec3(0, 0, 1), Vec3(1, 1, 0));  // through the centre: no turn
  step(s);
  EXPECT_NEAR(body_state(s, 0).velocity.x, 1.0, 1e-9);
  EXPECT_NEAR(body_state(s, 0).angular_velocity.y, 2.0, 1e-9);
  EXPECT_NEAR(body_state(s, 1).velocity.z, 0.5, 1e-9);  // 1 N s on 2 kg
  EXPECT_NEAR(glm::length(body_state(s, 1).angular_velocity), 0.0, 1e-12);
  EXPECT_THROW(set_body_velocity(s, 0, Vec3(std::nan(""), 0, 0), Vec3(0.0)), Error);
  EXPECT_THROW(apply_impulse(s, 1, Vec3(1e5, 0, 0), Vec3(0.0)), Error);
  EXPECT_THROW(apply_impulse(s, 7, Vec3(1, 0, 0), Vec3(0.0)), Error);
}

}  // namespace
}  // namespace shaker::physics
