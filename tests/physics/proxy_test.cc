// Kinematic proxies: a hand pushes a box with its own speed; an actor's own parts never touch;
// two actors' parts are reported and, by a pair rule, ignored.
#include <gtest/gtest.h>

#include <cmath>

#include "physics_fixtures.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::physics {
namespace {

using namespace testing;

TEST(PhysicsProxies, AHandMovingAtOneMetrePerSecondPushesABoxAtItsSpeed) {
  PhysicsModel m;
  m.bodies.push_back(box("crate", Vec3(0.2), Vec3(0.3, 0.1, 0), 1.0));
  m.actors.push_back({"pusher", &hand_character()});
  PhysicsState s = build_world(m, follow({[](double t) {
                                 return Transform{Vec3(t * 1.0, 0.1, 0), identity_quat()};
                               }}));
  run_to(s, 0.1);
  // Not touched yet (they meet at 0.15 s): only settling on the floor.
  EXPECT_NEAR(body_state(s, 0).position.x, 0.3, 1e-4);
  EXPECT_LT(std::abs(body_state(s, 0).velocity.x), 0.01);
  run_to(s, 0.8);
  const BodyState crate = body_state(s, 0);
  EXPECT_NEAR(crate.velocity.x, 1.0, 0.05);
  // Pushed face to face: the crate's centre 0.15 m ahead of the hand's.
  EXPECT_NEAR(crate.position.x, 0.8 + 0.15, 0.01);
  EXPECT_NEAR(crate.position.y, 0.1, 2e-3);
}

// The humanoid at rest, its frames as forward kinematics gives them, at `origin`.
ProxyDrive standing(std::vector<Vec3> origins) {
  return [origins](double, ActorTransforms& out) {
    for (size_t a = 0; a < origins.size(); ++a) {
      Pose p = humanoid().rest_pose();
      p.root += origins[a];
      world_transforms(humanoid(), p, out[a]);
    }
  };
}

std::vector<ContactEvent> run_frames(PhysicsState& s, int frames) {
  std::vector<ContactEvent> all;
  for (int f = 1; f <= frames; ++f) {
    const auto e = advance_frame(s, f / 30.0);
    all.insert(all.end(), e.begin(), e.end());
  }
  return all;
}

std::string actor_of(const std::string& name) { return name.substr(0, name.find('.')); }

TEST(PhysicsProxies, AnActorsOwnPartsNeverTouch) {
  PhysicsModel m;
  m.actors.push_back({"hero", &humanoid()});
  PhysicsState s = build_world(m, standing({Vec3(0.0)}));
  EXPECT_EQ(object_names(s).size(), size_t(humanoid().bodypart_count()) + 1);
  EXPECT_EQ(object_names(s)[12], "hero.R_Hand");
  EXPECT_TRUE(run_frames(s, 10).empty());
}

TEST(PhysicsProxies, TwoActorsPartsAreReportedAndCanBeIgnored) {
  PhysicsModel m;
  m.actors.push_back({"hero", &humanoid()});
  m.actors.push_back({"other", &humanoid()});
  PhysicsState s = build_world(m, standing({Vec3(0.0), Vec3(0.25, 0, 0)}));
  const auto events = run_frames(s, 3);
  ASSERT_FALSE(events.empty());
  for (const ContactEvent& e : events) {
    EXPECT_EQ(actor_of(e.a), "hero");
    EXPECT_EQ(actor_of(e.b), "other");
    EXPECT_EQ(e.phase, ContactPhase::kBegin);
    EXPECT_EQ(e.contact.impulse, 0.0);  // detected, never resolved
    EXPECT_GE(e.contact.depth, 0.0);
  }
  // Standing 0.25 m apart, their arms (0.17 m out from the shoulders) overlap by centimetres.
  double deepest = 0.0;
  for (const ContactEvent& e : events) deepest = std::max(deepest, e.contact.depth);
  EXPECT_GT(deepest, 0.01);
  EXPECT_LT(deepest, 0.25);
  m.pair_rules.push_back({"other", "hero", PairMode::kIgnore});
  PhysicsState quiet = build_world(m, standing({Vec3(0.0), Vec3(0.25, 0, 0)}));
  EXPECT_TRUE(run_frames(quiet, 3).empty());
}

// A ball thrown at a standing actor's chest (weightless, to aim straight): the actor is told
// which bodypart was hit, how hard and how fast, and the ball stops dead against the proxy.
TEST(PhysicsProxies, AnActorHitByABallGetsTheBodypartImpulseAndSpeed) {
  PhysicsModel m;
  m.gravity = Vec3(0.0);
  m.bodies.push_back(ball("ball1", 0.05, Vec3(0, 1.4, 1.5), 0.2));
  m.bodies[0].velocity = Vec3(0, 0, -5);
  m.actors.push_back({"hero", &humanoid()});
  PhysicsState s = build_world(m, standing({Vec3(0.0)}));
  const std::vector<ContactEvent> events = run_frames(s, 15);
  ASSERT_FALSE(events.empty());
  const ContactEvent& hit = events[0];
  EXPECT_EQ(hit.phase, ContactPhase::kBegin);
  EXPECT_EQ(hit.a, "ball1");
  EXPECT_EQ(hit.b, "hero.Chest");
  EXPECT_NEAR(hit.contact.speed, 5.0, 1e-6);
  // The chest's front face is 0.105 m ahead of its centre; the ball's centre 0.05 m further.
  EXPECT_NEAR(hit.t, (1.5 - 0.155) / 5.0, 1.5 / 240.0);
  EXPECT_NEAR(hit.contact.normal.z, 1.0, 1e-6);       // pushing the ball back along +z
  EXPECT_NEAR(hit.contact.impulse, 0.2 * 5.0, 0.05);  // m v: stopped dead (restitution 0)
  EXPECT_NEAR(body_state(s, 0).velocity.z, 0.0, 0.05);
}

TEST(PhysicsProxies, ANewDriveGivesNoVelocitySpike) {
  PhysicsModel m;
  m.bodies.push_back(box("crate", Vec3(0.2), Vec3(0.3, 0.1, 0), 1.0));
  m.actors.push_back({"pusher", &hand_character()});
  PhysicsState s = build_world(m, follow({[](double) {
                                 return Transform{Vec3(0, 0.1, 0), identity_quat()};
                               }}));
  run_to(s, 0.5);
  // The future jumps 10 cm closer; the hand moves from there, the crate is not flung.
  set_proxy_drive(s, follow({[](double) {
                    return Transform{Vec3(0.1, 0.1, 0), identity_quat()};
                  }}));
  run_to(s, 1.0);
  EXPECT_NEAR(body_state(s, 0).position.x, 0.3, 1e-4);
}

}  // namespace
}  // namespace shaker::physics
