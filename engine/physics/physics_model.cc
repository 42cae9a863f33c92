#include "physics/physics_model.h"

#include <cmath>
#include <set>

#include "core/error.h"

namespace shaker::physics {

namespace {

// Sizes the solver stays stable for at 240 Hz; beyond them Bullet's margins dominate.
constexpr double kMinSize = 1e-3;  // m
constexpr double kMaxSize = 100.0;
constexpr double kMaxMass = 1e5;   // kg
constexpr double kMaxSpeed = 1e3;  // m/s, rad/s

void check(bool ok, const std::string& what, const std::string& message) {
  if (!ok) throw Error(what + ": " + message);
}

void check_finite(const Vec3& v, const std::string& what, const char* field) {
  check(is_finite(v), what, std::string("'") + field + "' is not finite");
}

void check_speed(const Vec3& v, const std::string& what, const char* field) {
  check_finite(v, what, field);
  check(glm::length(v) <= kMaxSpeed, what,
        std::string("'") + field + "': expected at most " + format_number(kMaxSpeed) + ", got " +
            format_number(glm::length(v)));
}

void check_material(const Material& m, const std::string& what) {
  check(std::isfinite(m.friction) && m.friction >= 0.0 && m.friction <= 10.0, what,
        "'friction': expected 0..10, got " + format_number(m.friction));
  check(std::isfinite(m.restitution) && m.restitution >= 0.0 && m.restitution <= 1.0, what,
        "'restitution': expected 0..1, got " + format_number(m.restitution));
  check(std::isfinite(m.rolling_friction) && m.rolling_friction >= 0.0 && m.rolling_friction <= 1.0,
        what, "'rolling_friction': expected 0..1, got " + format_number(m.rolling_friction));
}

void check_extent(double s, const std::string& what) {
  check(std::isfinite(s) && s >= kMinSize && s <= kMaxSize, what,
        "'size': expected each in [" + format_number(kMinSize) + ", " + format_number(kMaxSize) +
            "] m, got " + format_number(s));
}

void check_hull(const std::vector<Vec3>& points, const std::string& what) {
  check(points.size() >= 4 && points.size() <= 256, what,
        "a convex hull needs 4..256 points, got " + std::to_string(points.size()));
  Vec3 lo(1e300), hi(-1e300);
  for (const Vec3& p : points) {
    check_finite(p, what, "points");
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  for (int i = 0; i < 3; ++i) check_extent(hi[i] - lo[i], what);
}

void check_shape(const ShapeDesc& s, const std::string& what) {
  if (s.kind == BodyShape::kConvexHull) return check_hull(s.points, what);
  check_finite(s.size, what, "size");
  check_extent(s.size.x, what);
  if (s.kind == BodyShape::kBox) {
    check_extent(s.size.y, what);
    check_extent(s.size.z, what);
  }
  if (s.kind == BodyShape::kCapsule || s.kind == BodyShape::kCylinder) check_extent(s.size.y, what);
  check(s.kind != BodyShape::kCapsule || s.size.y >= s.size.x, what,
        "a capsule's length (size y) must be at least its diameter (size x)");
}

void check_pose(const Transform& pose, const std::string& what) {
  check_finite(pose.translation, what, "position");
  check(is_finite(pose.rotation) && std::abs(glm::length(pose.rotation) - 1.0) < 1e-6, what,
        "'rotation' is not a unit quaternion");
}

void check_name(const std::string& name, std::set<std::string>& seen, const char* kind) {
  check(!name.empty(), kind, "an empty name");
  check(name != kFloorName, kind, "the name 'floor' is the floor's");
  check(seen.insert(name).second, kind, "a second object named " + describe_token(name));
}

void check_body(const BodyDesc& b) {
  const std::string what = "body " + describe_token(b.name);
  check(
      std::isfinite(b.mass) && b.mass > 0.0 && b.mass <= kMaxMass, what,
      "'mass': expected in (0, " + format_number(kMaxMass) + "] kg, got " + format_number(b.mass));
  check_shape(b.shape, what);
  check_pose(b.pose, what);
  check_speed(b.velocity, what, "velocity");
  check_speed(b.angular_velocity, what, "angular_velocity");
  check_material(b.material, what);
}

int actor_index(const PhysicsModel& model, const std::string& name) {
  std::vector<std::string> names;
  for (size_t i = 0; i < model.actors.size(); ++i) {
    if (model.actors[i].name == name) return int(i);
    names.push_back(model.actors[i].name);
  }
  throw Error("pair rule: unknown actor " + describe_token(name) + did_you_mean(name, names));
}

}  // namespace

void validate(const PhysicsModel& model) {
  check_finite(model.gravity, "physics", "gravity");
  check(glm::length(model.gravity) <= 1e3, "physics", "'gravity': expected at most 1000 m/s^2");
  check(std::isfinite(model.step_hz) && model.step_hz >= 30.0 && model.step_hz <= 10000.0,
        "physics", "'step_hz': expected 30..10000, got " + format_number(model.step_hz));
  check_material(model.floor_material, "the floor");
  std::set<std::string> seen;
  for (const BodyDesc& b : model.bodies) {
    check_name(b.name, seen, "a body");
    check_body(b);
  }
  for (const PropDesc& p : model.props) {
    check_name(p.name, seen, "a prop");
    const std::string what = "prop " + describe_token(p.name);
    check_shape(p.shape, what);
    check_pose(p.pose, what);
    check_material(p.material, what);
  }
  for (const ActorDesc& a : model.actors) {
    check_name(a.name, seen, "an actor");
    check(a.character != nullptr, "actor " + describe_token(a.name), "no character model");
  }
  for (const ActorPairRule& r : model.pair_rules) {
    actor_index(model, r.a);
    actor_index(model, r.b);
  }
}

PairMode pair_mode(const PhysicsModel& model, int actor_a, int actor_b) {
  for (const ActorPairRule& r : model.pair_rules) {
    const int a = actor_index(model, r.a), b = actor_index(model, r.b);
    if ((a == actor_a && b == actor_b) || (a == actor_b && b == actor_a)) return r.mode;
  }
  return actor_a == actor_b ? PairMode::kIgnore : PairMode::kDetect;
}

const char* body_shape_name(BodyShape kind) {
  switch (kind) {
    case BodyShape::kSphere:
      return "sphere";
    case BodyShape::kBox:
      return "box";
    case BodyShape::kCapsule:
      return "capsule";
    case BodyShape::kCylinder:
      return "cylinder";
    case BodyShape::kConvexHull:
      return "convex-hull";
  }
  return "?";
}

}  // namespace shaker::physics
