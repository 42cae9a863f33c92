// Ballistic flight without drag (gravity 9.81 m/s² down +Y): the launch velocity that carries a
// body from a release point to a target, chosen along the family of arcs that the thrower's
// legal speeds allow. The throw model plans its release with it; the catch model and the tests
// predict flights with ballistic_position.
#pragma once

#include <optional>
#include <string>

#include "core/math.h"

namespace shaker::motion {

inline constexpr double kGravity = 9.81;
// Closer than this horizontally a target has no meaningful arc (a hand-over, not a throw).
inline constexpr double kMinThrowDistance = 1.0;

struct LaunchSpeeds {
  double min = 0.0;  // m/s, the slowest release the style may deliver
  double max = 0.0;  // m/s, the fastest
};

struct BallisticLaunch {
  Vec3 velocity{0.0};                 // world, m/s
  double speed = 0.0;                 // |velocity|
  double elevation = 0.0;             // radians above the horizontal
  double flight_time = 0.0;           // s, release to target
  std::optional<std::string> report;  // set when the arc asked for was moved into the speeds
};

// p0 + v t + ½ g t² (g down +Y).
Vec3 ballistic_position(const Vec3& p0, const Vec3& velocity, double t, double g = kGravity);

// The rate the sandbox's world steps at (physics::PhysicsModel's step_hz).
inline constexpr double kSandboxStepHz = 240.0;

// The launch velocity whose steps of dt as Bullet integrates them (semi-implicit Euler: v += g
// dt, then x += v dt) lie on the drag-free parabola launched with `velocity`: ½ g dt higher.
// Launched with `velocity` itself the body falls ½ g dt t below the parabola (2 cm after 1 s).
Vec3 stepped_launch(const Vec3& velocity, double dt, double g = kGravity);

// The slowest launch speed that reaches a point `distance` metres away horizontally and
// `height` metres above the release: √(g (h + √(h² + d²))).
double minimum_launch_speed(double distance, double height, double g = kGravity);

// The farthest horizontal distance a launch at `speed` reaches at `height` above the release.
double maximum_throw_distance(double speed, double height, double g = kGravity);

// The launch from `from` to `to`. `arc` in [0, 1] runs the elevation from the low arc at the
// fastest legal speed (0, the fastest flight) through the slowest throw (0.5, the elevation
// that needs the least speed) to the high arc at the fastest legal speed (1, the highest);
// where the elevation asked for would need less than speeds.min, the arc on the same side at
// speeds.min is taken and reported. Throws shaker::Error for non-finite input, an arc outside
// [0, 1], speeds that are not 0 < min <= max, a target closer than kMinThrowDistance
// horizontally, or one that needs more than speeds.max (stating the speeds and the farthest
// distance they reach at that height).
BallisticLaunch plan_launch(const Vec3& from, const Vec3& to, double arc,
                            const LaunchSpeeds& speeds, double g = kGravity);

}  // namespace shaker::motion
