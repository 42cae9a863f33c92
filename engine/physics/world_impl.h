// Inside the physics module only (never included from outside engine/physics): the Bullet world
// behind PhysicsState, and the conversions between Bullet's types and the engine's.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "physics/physics_state.h"

namespace shaker::physics {

inline btVector3 to_bt(const Vec3& v) { return btVector3(v.x, v.y, v.z); }
inline Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
inline btTransform to_bt(const Transform& t) {
  const Quat& q = t.rotation;
  return btTransform(btQuaternion(q.x, q.y, q.z, q.w), to_bt(t.translation));
}
inline Transform from_bt(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  return {from_bt(t.getOrigin()), Quat(q.w(), q.x(), q.y(), q.z())};
}

enum class ObjectKind { kBody, kProxy, kProp, kFloor };

struct ObjectInfo {
  ObjectKind kind = ObjectKind::kBody;
  int index = 0;      // body, actor or prop index
  int bodypart = -1;  // proxies
  Transform local;    // proxies: the solid's centre in the bodypart's frame
};

struct Hold {
  int actor = -1;  // -1: not held
  int bodypart = -1;
  Transform offset;  // the body in the bodypart's frame
};

// A body moved kinematically along a polyline (prop_path.cc): the points from where it was when
// it began, and the times it reaches each.
struct PropPath {
  std::vector<Vec3> points;   // world, the first where it began
  std::vector<double> times;  // s of world time, per point
  bool moving() const { return !points.empty(); }
  Vec3 at(double t) const;
};

// After a release the body ignores its releasing actor until it is kReleaseClearance clear of the
// releasing bodypart's bounding box.
struct ReleaseGap {
  int actor = -1;  // -1: none
  int bodypart = -1;
};

// The dispatcher asks the rules below for every pair, every substep.
class Dispatcher : public btCollisionDispatcher {
 public:
  Dispatcher(btCollisionConfiguration* config, const PhysicsState::Impl* w)
      : btCollisionDispatcher(config), w_(w) {}
  bool needsCollision(const btCollisionObject* a, const btCollisionObject* b) override;
  bool needsResponse(const btCollisionObject* a, const btCollisionObject* b) override;

 private:
  const PhysicsState::Impl* w_;
};

struct PhysicsState::Impl {
  PhysicsModel model;
  ProxyDrive drive;
  double dt = 0.0;
  long steps = 0;

  // Declared in the order Bullet needs them destroyed in reverse: the world first.
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<Dispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btOverlapFilterCallback> filter;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> objects;  // by object id
  std::unique_ptr<btDiscreteDynamicsWorld> world;

  std::vector<ObjectInfo> info;  // by object id
  std::vector<std::string> names;
  std::vector<int> first_proxy;              // per actor
  std::vector<std::vector<PairMode>> modes;  // per actor pair
  std::vector<btVector3> inertia;            // per body, local
  ActorTransforms drive_out;                 // the bodyparts at the current time
  std::vector<Hold> holds;                   // per body
  std::vector<PropPath> paths;               // per body
  std::vector<ReleaseGap> gaps;              // per body
  std::vector<Contact> touching;
  std::vector<btVector3> pre_linear, pre_angular;  // per object, before the step
};

// The collision rules (physics_rules.cc): whether two objects are tested at all (static rules
// and the holds), and whether a tested pair is resolved (never between two kinematic objects).
bool rules_collide(const PhysicsState::Impl& w, int a, int b);
bool rules_respond(const PhysicsState::Impl& w, int a, int b);
std::unique_ptr<btOverlapFilterCallback> make_filter(const PhysicsState::Impl* w);

// Shapes (physics_shapes.cc).
std::unique_ptr<btCollisionShape> body_shape(const ShapeDesc& s);
std::unique_ptr<btCollisionShape> proxy_shape(const Shape& s);
// CCD settings from the shape: the smallest full extent.
double smallest_extent(const ShapeDesc& s);

inline int object_id(const btCollisionObject* o) { return o->getUserIndex(); }
// Forgets every contact point the body has (after its collision rules changed).
void clear_manifolds(PhysicsState::Impl& w, const btCollisionObject* o);
bool is_kinematic(const PhysicsState::Impl& w, int id);
// A body made kinematic (held, or moved along a path) and dynamic again (connections.cc).
void set_kinematic(PhysicsState::Impl& w, int body);
void set_dynamic(PhysicsState::Impl& w, int body);
// The bodies moving along paths placed at t, and those whose path has ended by t let go at rest.
void place_paths(PhysicsState::Impl& w, double t);
void end_paths(PhysicsState::Impl& w, double t);

}  // namespace shaker::physics
