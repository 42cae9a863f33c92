// The world on its own: determinism (two runs, a rebuilt run beside a running one), a dropped
// ball resting at its radius, restitution's bounce heights, a ballistic flight.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "physics/body_trajectory.h"
#include "physics_fixtures.h"

namespace shaker::physics {
namespace {

using namespace testing;

PhysicsModel pile() {
  PhysicsModel m;
  for (int i = 0; i < 6; ++i) {
    m.bodies.push_back(ball("ball" + std::to_string(i), 0.1, Vec3(0.03 * i, 0.3 + 0.25 * i, 0)));
    m.bodies.push_back(box("box" + std::to_string(i), Vec3(0.2, 0.1, 0.3),
                           Vec3(-0.05 * i, 0.2 + 0.3 * i, 0.02 * i)));
  }
  m.bodies[3].angular_velocity = Vec3(1, 2, 3);
  m.props.push_back(
      {"table", {BodyShape::kBox, Vec3(1, 0.1, 1), {}}, {Vec3(0, 0.05, 0), identity_quat()}, {}});
  return m;
}

bool same_bits(const BodyState& a, const BodyState& b) {
  return std::memcmp(&a, &b, sizeof(BodyState)) == 0;
}

void expect_same(const PhysicsState& x, const PhysicsState& y) {
  for (int i = 0; i < body_count(x); ++i)
    ASSERT_TRUE(same_bits(body_state(x, i), body_state(y, i))) << "body " << i;
}

TEST(PhysicsWorld, TwoRunsAreBitIdenticalEveryStep) {
  PhysicsState a = build_world(pile()), b = build_world(pile());
  for (int k = 0; k < 480; ++k) {
    step(a);
    step(b);
    expect_same(a, b);
  }
  EXPECT_GT(std::abs(body_state(a, 3).position.x - 0.09), 1e-3);  // it did move
}

TEST(PhysicsWorld, ARebuiltAndReplayedWorldContinuesBitForBit) {
  PhysicsState a = build_world(pile());
  run_to(a, 1.0);
  PhysicsState b = build_world(pile());  // a second world alive beside the first
  run_to(b, 1.0);
  expect_same(a, b);
  for (int k = 0; k < 240; ++k) {
    step(a);
    step(b);
    expect_same(a, b);
  }
}

TEST(PhysicsWorld, ADroppedBallRestsAtItsRadius) {
  PhysicsModel m;
  m.bodies.push_back(ball("ball1", 0.11, Vec3(0, 1.0, 0)));
  PhysicsState s = build_world(m);
  run_to(s, 3.0);
  const BodyState b = body_state(s, 0);
  EXPECT_NEAR(b.position.y, 0.11, 1e-3);
  EXPECT_NEAR(b.position.x, 0.0, 1e-9);
  EXPECT_LT(glm::length(b.velocity), 1e-3);
}

// Bullet multiplies the two restitutions: the floor's default 1 leaves the ball's own e, so a
// drop from h rises to e^2 h.
TEST(PhysicsWorld, RestitutionSetsTheBounceHeight) {
  for (const double e : {0.5, 0.8}) {
    PhysicsModel m;
    m.bodies.push_back(ball("ball1", 0.05, Vec3(0, 1.05, 0)));
    m.bodies[0].material.restitution = e;
    PhysicsState s = build_world(m);
    double peak = 0.0;
    bool fell = false;
    while (time(s) < 1.5) {
      step(s);
      const BodyState b = body_state(s, 0);
      if (b.velocity.y < -1.0) fell = true;
      if (fell && b.velocity.y > 0.0) peak = std::max(peak, b.position.y - 0.05);
      if (fell && peak > 0.0 && b.velocity.y < 0.0) break;
    }
    EXPECT_NEAR(peak, e * e * 1.0, 0.03 * e * e) << "e = " << e;
  }
}

TEST(PhysicsWorld, ABallFliesTheBallisticPath) {
  PhysicsModel m;
  m.bodies.push_back(ball("ball1", 0.05, Vec3(0, 1.5, 0), 0.2));
  const Vec3 v0(3.0, 4.0, 1.0);
  m.bodies[0].velocity = v0;
  PhysicsState s = build_world(m);
  const double g = 9.81, y0 = 1.5 - 0.05;  // the centre lands at y = radius
  const double t_land = (v0.y + std::sqrt(v0.y * v0.y + 2 * g * y0)) / g;
  Vec3 landed(0.0);
  while (time(s) < 3.0) {
    step(s);
    if (body_state(s, 0).position.y <= 0.0505 && landed == Vec3(0.0)) {
      landed = body_state(s, 0).position;
      EXPECT_NEAR(time(s), t_land, 1.5 / 240.0);
    }
  }
  const Vec3 analytic(v0.x * t_land, 0.05, v0.z * t_land);
  EXPECT_LT(glm::length(Vec3(landed.x, 0.05, landed.z) - analytic), 0.01);
}

TEST(PhysicsWorld, TrajectoriesRecordEveryFrameAndInterpolate) {
  PhysicsModel m;
  m.gravity = Vec3(0.0);
  m.floor = false;
  m.bodies.push_back(ball("ball1", 0.05, Vec3(0, 1, 0)));
  m.bodies[0].velocity = Vec3(1.5, 0, 0);
  PhysicsState s = build_world(m);
  std::vector<BodyTrajectory> tr = start_trajectories(s, 30.0);
  for (int f = 1; f <= 30; ++f) {
    advance_frame(s, f / 30.0);
    record_frame(s, tr);
  }
  ASSERT_EQ(tr[0].frames.size(), 31u);
  EXPECT_EQ(step_count(s), 240);
  EXPECT_NEAR(tr[0].at(0.5).position.x, 0.75, 1e-9);
  EXPECT_NEAR(tr[0].at(0.51).position.x, 0.765, 1e-9);
  EXPECT_NEAR(tr[0].at(-1.0).position.x, 0.0, 1e-12);
  EXPECT_NEAR(tr[0].at(9.0).position.x, 1.5, 1e-9);
  EXPECT_THROW(BodyTrajectory{}.at(0.0), Error);
}

}  // namespace
}  // namespace shaker::physics
