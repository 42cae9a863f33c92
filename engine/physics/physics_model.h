// The static model of a physics world (MuJoCo's mjModel): gravity, the fixed step, the floor,
// static props, rigid bodies and the actors whose bodyparts become kinematic proxies (thesis
// 7.2). Plain descriptions only, so scene files, tests and benchmarks all build one; Bullet
// never shows here. `validate` refuses every bad field before a world is built.
#pragma once

#include <string>
#include <vector>

#include "core/math.h"
#include "skeleton/character_model.h"

namespace shaker::physics {

enum class BodyShape { kSphere, kBox, kCapsule, kCylinder, kConvexHull };

// `size` as scene files write it: sphere — diameter in x; box — full extents; capsule — diameter
// in x, full length along Y (caps included) in y; cylinder — diameter in x, height along Y in y.
// A convex hull takes `points` in the body's frame (about its centre of mass) instead.
struct ShapeDesc {
  BodyShape kind = BodyShape::kBox;
  Vec3 size{0.2};
  std::vector<Vec3> points;
};

// Bullet multiplies the two materials' values at a contact, so static things default to 1: a
// body's own values then decide how it slides, bounces and rolls on them.
struct Material {
  double friction = 0.5;
  double restitution = 0.0;
  double rolling_friction = 0.0;
};
inline constexpr Material kStaticMaterial{1.0, 1.0, 1.0};

struct BodyDesc {
  std::string name;
  ShapeDesc shape;
  double mass = 1.0;           // kg
  Transform pose;              // of the centre of mass
  Vec3 velocity{0.0};          // m/s
  Vec3 angular_velocity{0.0};  // rad/s, world frame
  Material material;
};

// A static solid (tables, platforms, posts).
struct PropDesc {
  std::string name;
  ShapeDesc shape;
  Transform pose;
  Material material = kStaticMaterial;
};

// Every bodypart of the character becomes a kinematic proxy named "<name>.<bodypart>".
struct ActorDesc {
  std::string name;
  const CharacterModel* character = nullptr;
};

// kDetect reports the pair's contacts without resolving them (two kinematic proxies never push).
enum class PairMode { kIgnore, kDetect };

// A rule for two actors' proxies; a == b is an actor's own parts. Without a rule an actor's own
// parts are ignored and two actors' parts detected.
struct ActorPairRule {
  std::string a;
  std::string b;
  PairMode mode = PairMode::kDetect;
};

struct PhysicsModel {
  Vec3 gravity{0.0, -9.81, 0.0};
  double step_hz = 240.0;
  bool floor = true;  // the plane y = 0
  Material floor_material = kStaticMaterial;
  std::vector<PropDesc> props;
  std::vector<BodyDesc> bodies;
  std::vector<ActorDesc> actors;
  std::vector<ActorPairRule> pair_rules;
  bool persist_events = false;  // one contact-persist per frame per touching pair
};

inline constexpr const char* kFloorName = "floor";

// Throws shaker::Error naming the first bad field (which body, what was expected).
void validate(const PhysicsModel& model);

// The mode of the pair of actors (indices into model.actors).
PairMode pair_mode(const PhysicsModel& model, int actor_a, int actor_b);

const char* body_shape_name(BodyShape kind);

}  // namespace shaker::physics
