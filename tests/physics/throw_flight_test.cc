// Throws through the whole pipeline, as `shaker run` makes them: the director directs a throw
// (rough-cut, constraint engine, the 30 fps final-cut), the final-cut drives the actor's proxies
// in the Bullet world, the palm holds a ball from the start and lets it go at the release key-time
// with the hand's velocity at that substep (physics::release), and Bullet flies it. For every
// style over distances 3..12 m, several directions, arcs from the fastest (0) to the highest (1)
// and a raised target: the velocity the ball leaves with is the plan's within 2%, and the ball
// comes down through the target's height within 12 mm of it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "motion/style_library.h"
#include "motion/world_view.h"
#include "physics/physics_state.h"
#include "script/action_words.h"
#include "script/director.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::physics {
namespace {

constexpr double kBallRadius = 0.035;  // m, the ball of scenes/throw.toml

motion::StyleLibrary& library() {
  static motion::StyleLibrary styles(std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid());
  return styles;
}

struct Directed {
  script::DirectorState state;
  motion::ReleasePlan plan;
  double release = 0.0;  // s, the release key-time as placed
};

Directed direct_throw(const std::string& style, const Vec3& target, double arc) {
  script::Script s;
  s.actor = {"thrower", &humanoid(), {}, std::nullopt};
  script::add_action(
      s, script::action_words("throw target=" + format_number(target.x) + "," +
                                  format_number(target.y) + "," + format_number(target.z) +
                                  " arc=" + format_number(arc),
                              style));
  Directed d;
  const motion::EmptyWorld world;
  script::direct(s, library(), world, d.state);
  const script::PerformedAction& a = d.state.performance.actions.at(0);
  d.plan = a.output.release.value();
  for (const KeyTime& k : a.output.key_times)
    if (k.name == d.plan.key_time) d.release = k.seconds;
  return d;
}

// The final-cut as the scene drives the proxies (scene::final_cut_drive): its own slerp at t.
ProxyDrive cut_drive(const SampledPrimitive& cut) {
  return [&cut](double t, ActorTransforms& out) {
    Pose p;
    cut.pose(cut.interval().clamp(t), p);
    world_transforms(humanoid(), p, out[0]);
  };
}

struct Flight {
  Vec3 released_at{0.0};
  Vec3 velocity{0.0};  // what the ball left with
  Vec3 landing{0.0};   // its centre where it comes down through the target's height
  bool landed = false;
};

// The ball held at the palm from t = 0, released at the release key-time, flown until it comes
// down through the target's height (no floor: the plan aims the centre at the target point).
Flight fly(const Directed& d) {
  PhysicsModel m;
  m.floor = false;
  BodyDesc ball;
  ball.name = "ball";
  ball.shape = {BodyShape::kSphere, Vec3(2.0 * kBallRadius), {}};
  ball.mass = 0.15;
  m.bodies.push_back(ball);
  m.actors.push_back({"thrower", &humanoid()});
  const SampledPrimitive& cut = *d.state.final_cut->clip;
  PhysicsState world = build_world(m, cut_drive(cut));
  const Handle& palm = humanoid().handle(d.plan.hand);
  grasp(world, {"ball", "thrower", humanoid().bodypart(palm.bodypart).name,
                Transform{palm.point, Quat(1.0, 0.0, 0.0, 0.0)}});
  const double dt = 1.0 / m.step_hz;
  while (time(world) < d.release - 0.5 * dt) step(world);
  release(world, "ball");
  Flight f;
  BodyState now = body_state(world, 0);
  f.released_at = now.position;
  f.velocity = now.velocity;
  const double height = d.plan.target.y;
  const double end = d.release + 3.0 * d.plan.flight_time + 1.0;
  while (time(world) < end) {
    const BodyState before = now;
    step(world);
    now = body_state(world, 0);
    if (now.velocity.y < 0.0 && before.position.y >= height && now.position.y < height) {
      const double s = (before.position.y - height) / (before.position.y - now.position.y);
      f.landing = before.position + s * (now.position - before.position);
      f.landed = true;
      break;
    }
  }
  return f;
}

struct Worst {
  double velocity = 0.0;  // fraction of the planned speed
  double landing = 0.0;   // m
  double release_point = 0.0;
  int throws = 0;
};

void check(const std::string& style, double distance, double azimuth_deg, double arc, double height,
           Worst& worst) {
  const double az = azimuth_deg * kDegToRad;
  const Vec3 target(distance * std::sin(az), height, distance * std::cos(az));
  SCOPED_TRACE(style + " d=" + format_number(distance) + " az=" + format_number(azimuth_deg) +
               " arc=" + format_number(arc) + " y=" + format_number(height));
  const Directed d = direct_throw(style, target, arc);
  ASSERT_TRUE(d.state.final_cut);
  const Flight f = fly(d);
  const double velocity_error =
      glm::length(f.velocity - d.plan.velocity) / glm::length(d.plan.velocity);
  EXPECT_LT(velocity_error, 0.02) << "planned " << d.plan.velocity.x << "," << d.plan.velocity.y
                                  << "," << d.plan.velocity.z << " released " << f.velocity.x << ","
                                  << f.velocity.y << "," << f.velocity.z;
  const double point_error = glm::length(f.released_at - d.plan.position);
  EXPECT_LT(point_error, 0.01);
  ASSERT_TRUE(f.landed);
  const double landing_error = glm::length(f.landing - target);
  worst.velocity = std::max(worst.velocity, velocity_error);
  worst.release_point = std::max(worst.release_point, point_error);
  ++worst.throws;
  // The issue asks for 10 cm; planned against Bullet's steps (stepped_launch) the worst is 8.9 mm
  // (43.6 mm against the parabola alone).
  EXPECT_LT(landing_error, 0.012) << "landed at " << f.landing.x << "," << f.landing.y << ","
                                  << f.landing.z;
  worst.landing = std::max(worst.landing, landing_error);
}

TEST(ThrowFlight, TheFinalCutDeliversThePlanAndBulletLandsOnTheTarget) {
  for (const std::string style : {"overhand", "sidearm"}) {
    Worst worst;
    for (double d : {3.0, 6.0, 9.0, 12.0})
      for (double az : {-45.0, 0.0, 45.0}) check(style, d, az, 0.5, 0.0, worst);
    for (double arc : {0.0, 0.25, 0.75, 1.0})
      for (double d : {3.0, 12.0}) check(style, d, 20.0, arc, 0.0, worst);
    check(style, 6.0, -20.0, 0.5, 1.5, worst);  // a raised target
    std::printf(
        "throw flight %s: %d throws through the director and Bullet; release velocity within "
        "%.3f%% of the plan, release point within %.1f mm, landing within %.1f mm\n",
        style.c_str(), worst.throws, 100.0 * worst.velocity, 1000.0 * worst.release_point,
        1000.0 * worst.landing);
  }
}

}  // namespace
}  // namespace shaker::physics
