// Every body shape comes to rest where its geometry says, and a released body clears the hand
// that threw it; a world with a moving hand and a hand-over repeats bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/event_log.h"
#include "physics_fixtures.h"

namespace shaker::physics {
namespace {

using namespace testing;

double rest_height(const ShapeDesc& shape, const Quat& rotation = identity_quat()) {
  PhysicsModel m;
  BodyDesc b;
  b.name = "body";
  b.shape = shape;
  b.pose = {Vec3(0, 0.4, 0), rotation};
  m.bodies.push_back(b);
  PhysicsState s = build_world(m);
  run_to(s, 2.0);
  EXPECT_LT(glm::length(body_state(s, 0).velocity), 1e-2) << body_shape_name(shape.kind);
  return body_state(s, 0).position.y;
}

TEST(PhysicsShapes, EachShapeRestsOnTheFloorAtItsHalfHeight) {
  EXPECT_NEAR(rest_height({BodyShape::kBox, Vec3(0.3, 0.1, 0.2), {}}), 0.05, 1e-3);
  EXPECT_NEAR(rest_height({BodyShape::kSphere, Vec3(0.2), {}}), 0.1, 1e-3);
  // Upright cylinders stand on their base; a capsule falls over onto its side.
  EXPECT_NEAR(rest_height({BodyShape::kCylinder, Vec3(0.2, 0.3, 0), {}}), 0.15, 1e-3);
  const Quat lying = axis_angle(Vec3(0, 0, 1), 0.5 * kPi);
  EXPECT_NEAR(rest_height({BodyShape::kCapsule, Vec3(0.1, 0.4, 0), {}}, lying), 0.05, 1e-3);
  // A tetrahedron-like hull with a flat base at y = -0.05 about its centre of mass.
  const std::vector<Vec3> hull = {Vec3(-0.1, -0.05, -0.1), Vec3(0.1, -0.05, -0.1),
                                  Vec3(-0.1, -0.05, 0.1), Vec3(0.1, -0.05, 0.1), Vec3(0, 0.1, 0)};
  EXPECT_NEAR(rest_height({BodyShape::kConvexHull, Vec3(0), hull}), 0.05, 3e-3);
}

// A hand at 1 m/s along +x with a ball held 10 cm ahead (touching its face), released at
// 0.3 s; the hand goes on beside the ball, touching it, until 0.35 s, stops, and from 0.5 s
// chases it at 3 m/s. Touching after the release is ignored; once the ball is 5 cm clear (at
// 0.4 s) the hand may push it again, and does when it catches up (at 0.575 s).
Transform chase(double t) {
  const double x = t <= 0.35 ? t : t <= 0.5 ? 0.35 : 0.35 + 3.0 * (t - 0.5);
  return {Vec3(x, 1, 0), identity_quat()};
}

TEST(PhysicsShapes, AReleasedBallIgnoresTheReleasingHandUntilItIsClear) {
  PhysicsModel m;
  m.gravity = Vec3(0.0);
  m.floor = false;
  m.bodies.push_back(ball("ball1", 0.05, Vec3(0.1, 1, 0), 0.1));
  m.actors.push_back({"hero", &hand_character()});
  PhysicsState s = build_world(m, follow({chase}));
  grasp(s, {"ball1", "hero", "Body", Transform{Vec3(0.1, 0, 0), identity_quat()}});
  run_to(s, 0.3);
  release(s, "ball1");
  EXPECT_NEAR(body_state(s, 0).velocity.x, 1.0, 1e-6);
  std::vector<ContactEvent> events;
  for (int f = 10; f <= 24; ++f) {
    const auto e = advance_frame(s, f / 30.0);
    events.insert(events.end(), e.begin(), e.end());
  }
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].a, "ball1");
  EXPECT_EQ(events[0].b, "hero.Body");
  EXPECT_EQ(events[0].phase, ContactPhase::kBegin);
  EXPECT_NEAR(events[0].t, 0.575, 2.0 / 240.0);
  EXPECT_NEAR(events[0].contact.speed, 2.0, 0.05);     // 3 m/s against 1 m/s
  EXPECT_NEAR(body_state(s, 0).velocity.x, 3.0, 0.1);  // pushed on at the hand's speed
}

std::string run_with_hand_over() {
  PhysicsModel m;
  m.bodies.push_back(ball("ball1", 0.05, Vec3(0, 1, 0.3), 0.2));
  m.bodies.push_back(box("crate", Vec3(0.2), Vec3(0.5, 0.1, 0)));
  m.actors.push_back({"hero", &hand_character()});
  m.actors.push_back({"friend", &hand_character()});
  const auto sweep = [](double t) {
    return Transform{Vec3(-0.5 + t, 0.1, 0), axis_angle(Vec3(0, 1, 0), t)};
  };
  const auto still = [](double) { return Transform{Vec3(0, 1, 0.5), identity_quat()}; };
  PhysicsState s = build_world(m, follow({sweep, still}));
  std::string log;
  for (int f = 1; f <= 60; ++f) {
    if (f == 10) grasp(s, {"ball1", "friend", "Body", {}});
    if (f == 30) release(s, "ball1");
    log += event_lines(advance_frame(s, f / 30.0));
    const BodyState b = body_state(s, 1);
    log += event_line({time(s),
                       ContactPhase::kPersist,
                       "crate",
                       "-",
                       {0, 0, b.position, b.velocity, b.angular_velocity.y, b.rotation.w}});
  }
  return log;
}

TEST(PhysicsShapes, AWorldWithProxiesAndGraspsRepeatsExactly) {
  const std::string a = run_with_hand_over();
  EXPECT_NE(a.find("\"a\": \"crate\", \"b\": \"hero.Body\""), std::string::npos);
  EXPECT_EQ(a, run_with_hand_over());
}

}  // namespace
}  // namespace shaker::physics
