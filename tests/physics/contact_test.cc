// Contact events: merged per frame, begin and end exactly once per touch, in a stable order, and
// written as events.jsonl lines.
#include <gtest/gtest.h>

#include "physics/event_log.h"
#include "physics_fixtures.h"

namespace shaker::physics {
namespace {

using namespace testing;

const std::vector<std::string> kNames = {"ball1", "ball2", "floor"};

Contact touch(int a, int b, double impulse = 1.0) {
  return {a, b, Vec3(0, 0.1, 0), Vec3(0, 1, 0), impulse, 2.0};
}

TEST(PhysicsContacts, AFlickerInsideAFrameMergesIntoOneChange) {
  // Touching at the start, apart, touching again at the end: it persists (asked for persists).
  const std::vector<SubstepContacts> flicker = {
      {0.1, {}}, {0.2, {touch(0, 2, 0.5)}}, {0.3, {touch(0, 2, 0.25)}}};
  auto e = merge_frame({touch(0, 2)}, flicker, 0.3, true, kNames);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].phase, ContactPhase::kPersist);
  EXPECT_EQ(e[0].contact.impulse, 0.75);
  EXPECT_TRUE(merge_frame({touch(0, 2)}, flicker, 0.3, false, kNames).empty());
  // Touching only inside the frame: one begin at its first substep, one end after its last.
  const std::vector<SubstepContacts> inside = {
      {0.1, {}}, {0.2, {touch(0, 2)}}, {0.3, {touch(0, 1), touch(0, 2)}}, {0.4, {touch(0, 1)}}};
  e = merge_frame({}, inside, 0.4, false, kNames);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].t, 0.2);
  EXPECT_EQ(e[0].phase, ContactPhase::kBegin);
  EXPECT_EQ(e[0].b, "floor");
  EXPECT_EQ(e[1].t, 0.3);
  EXPECT_EQ(e[1].b, "ball2");
  EXPECT_EQ(e[2].t, 0.4);
  EXPECT_EQ(e[2].phase, ContactPhase::kEnd);
  EXPECT_EQ(e[2].b, "floor");
}

TEST(PhysicsContacts, ABouncingBallBeginsAndEndsOncePerTouch) {
  PhysicsModel m;
  m.bodies.push_back(ball("ball1", 0.05, Vec3(0, 0.85, 0)));
  m.bodies[0].material.restitution = 0.6;
  PhysicsState s = build_world(m);
  std::vector<ContactEvent> all;
  int touches = 0;  // substep runs of touching, counted directly
  bool was = false;
  for (int f = 1; f <= 90; ++f) {
    const double frame_t = f / 30.0;
    const std::vector<Contact> before = touching(s);
    while (time(s) < frame_t - 1e-9) {
      step(s);
      const bool now = !touching(s).empty();
      touches += now && !was;
      was = now;
    }
    const std::vector<ContactEvent> e =
        merge_frame(before, {{time(s), touching(s)}}, frame_t, false, object_names(s));
    (void)e;
  }
  // The same through advance_frame, in a fresh world.
  PhysicsState t = build_world(m);
  for (int f = 1; f <= 90; ++f) {
    const auto e = advance_frame(t, f / 30.0);
    all.insert(all.end(), e.begin(), e.end());
  }
  ASSERT_GE(all.size(), 4u);
  int begins = 0, ends = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].a, "ball1");
    EXPECT_EQ(all[i].b, "floor");
    EXPECT_EQ(all[i].phase, i % 2 == 0 ? ContactPhase::kBegin : ContactPhase::kEnd) << i;
    begins += all[i].phase == ContactPhase::kBegin;
    ends += all[i].phase == ContactPhase::kEnd;
  }
  EXPECT_LE(begins, touches);  // a touch that flickers within a frame merges
  EXPECT_GE(begins, ends);
  // The first landing: the centre falls 0.8 m, at about sqrt(2 h / g) = 0.404 s.
  EXPECT_NEAR(all[0].t, 0.404, 2.0 / 240.0);
  EXPECT_NEAR(all[0].contact.speed, std::sqrt(2 * 9.81 * 0.8), 0.05);
  EXPECT_GT(all[0].contact.impulse, 0.0);
  EXPECT_NEAR(all[0].contact.normal.y, 1.0, 1e-6);  // from the floor towards the ball
  // Within the half substep the ball travels at 4 m/s (8 mm) of the floor.
  EXPECT_NEAR(all[0].contact.point.y, 0.0, 8e-3);
}

// The begins of a run, through advance_frame at 30 fps for `seconds`.
std::vector<ContactEvent> begins_of(const PhysicsModel& m, double seconds) {
  PhysicsState s = build_world(m);
  std::vector<ContactEvent> out;
  for (int f = 1; f <= int(seconds * 30.0); ++f)
    for (const ContactEvent& e : advance_frame(s, f / 30.0))
      if (e.phase == ContactPhase::kBegin) out.push_back(e);
  return out;
}

// A fast ball that Bullet stops and sends back within one step ends the step centimetres from
// the surface it struck: the touch is the solver's impulse, not the points' final distance.
TEST(PhysicsContacts, AFastBallBouncedWithinOneStepBeginsOnce) {
  PhysicsModel wall;
  wall.floor = false;
  wall.gravity = Vec3(0.0);
  wall.props.push_back({"wall", {BodyShape::kBox, Vec3(1, 1, 0.01), {}}, {}, kStaticMaterial});
  wall.bodies.push_back(ball("ball1", 0.035, Vec3(0, 0, -1), 0.15));
  wall.bodies[0].velocity = Vec3(0, 0, 25);
  wall.bodies[0].material.restitution = 0.8;
  std::vector<ContactEvent> e = begins_of(wall, 0.5);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].a, "ball1");
  EXPECT_EQ(e[0].b, "wall");
  // 0.965 m to the wall's face at 25 m/s: 38.6 ms, within a substep.
  EXPECT_NEAR(e[0].t, 0.965 / 25.0, 1.5 / 240.0);
  EXPECT_GT(e[0].contact.impulse, 0.0);
  EXPECT_NEAR(e[0].contact.speed, 25.0, 0.5);

  PhysicsModel floor;
  floor.bodies.push_back(ball("ball1", 0.035, Vec3(0, 1.035, 0), 0.15));
  floor.bodies[0].velocity = Vec3(0, -24, 0);
  floor.bodies[0].material.restitution = 0.8;
  e = begins_of(floor, 0.1);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].b, "floor");
  EXPECT_GT(e[0].contact.impulse, 0.0);
  EXPECT_GT(e[0].contact.speed, 24.0);
}

TEST(PhysicsContacts, AnEventIsOneJsonLine) {
  ContactEvent e{3.46666666,
                 ContactPhase::kBegin,
                 "ball1",
                 "hero.R_Hand",
                 {0, 12, Vec3(0.5, 1.25, -0.123456), Vec3(0, 1, 0), 0.8, 2.1}};
  EXPECT_EQ(event_line(e),
            "{\"t\": 3.4667, \"type\": \"contact-begin\", \"a\": \"ball1\", \"b\": "
            "\"hero.R_Hand\", \"point\": [0.5, 1.25, -0.1235], \"normal\": [0, 1, 0], "
            "\"impulse\": 0.8, \"speed\": 2.1}");
  e.phase = ContactPhase::kEnd;
  EXPECT_EQ(event_lines({e, e}).size(), 2 * (event_line(e).size() + 1));
  e.contact.speed = std::nan("");
  EXPECT_THROW(event_line(e), Error);
}

}  // namespace
}  // namespace shaker::physics
