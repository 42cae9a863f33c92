// Which objects collide: the broadphase filter keeps the rules that never change (static objects
// never meet, proxies never touch props or the floor, the actors' pair modes), the dispatcher
// adds the holds and release gaps, which change at grasps and releases and are asked every
// substep. Filtering by ids scales better than per-object ignore lists, which CCD skips
// (bullet3 #691).
#include "physics/world_impl.h"

namespace shaker::physics {

namespace {

bool is_static(ObjectKind k) { return k == ObjectKind::kProp || k == ObjectKind::kFloor; }

bool static_collide(const PhysicsState::Impl& w, int a, int b) {
  const ObjectInfo& x = w.info[a];
  const ObjectInfo& y = w.info[b];
  if (is_static(x.kind) && is_static(y.kind)) return false;
  if (x.kind == ObjectKind::kProxy && is_static(y.kind)) return false;
  if (y.kind == ObjectKind::kProxy && is_static(x.kind)) return false;
  if (x.kind == ObjectKind::kProxy && y.kind == ObjectKind::kProxy)
    return w.modes[x.index][y.index] != PairMode::kIgnore;
  return true;
}

// A body's own exclusions: its holder's proxies, its releasing actor's until the gap opens.
bool body_excludes(const PhysicsState::Impl& w, const ObjectInfo& body, const ObjectInfo& other) {
  const Hold& h = w.holds[body.index];
  if (h.actor >= 0 &&
      (is_static(other.kind) || (other.kind == ObjectKind::kProxy && other.index == h.actor)))
    return true;
  const ReleaseGap& g = w.gaps[body.index];
  return g.actor >= 0 && other.kind == ObjectKind::kProxy && other.index == g.actor;
}

class Filter : public btOverlapFilterCallback {
 public:
  explicit Filter(const PhysicsState::Impl* w) : w_(w) {}
  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    const auto* a = static_cast<const btCollisionObject*>(p0->m_clientObject);
    const auto* b = static_cast<const btCollisionObject*>(p1->m_clientObject);
    return static_collide(*w_, object_id(a), object_id(b));
  }

 private:
  const PhysicsState::Impl* w_;
};

}  // namespace

bool is_kinematic(const PhysicsState::Impl& w, int id) {
  const ObjectInfo& x = w.info[id];
  return x.kind == ObjectKind::kProxy ||
         (x.kind == ObjectKind::kBody &&
          (w.holds[x.index].actor >= 0 || w.paths[x.index].moving()));
}

bool rules_collide(const PhysicsState::Impl& w, int a, int b) {
  if (!static_collide(w, a, b)) return false;
  const ObjectInfo& x = w.info[a];
  const ObjectInfo& y = w.info[b];
  if (x.kind == ObjectKind::kBody && body_excludes(w, x, y)) return false;
  if (y.kind == ObjectKind::kBody && body_excludes(w, y, x)) return false;
  return true;
}

bool rules_respond(const PhysicsState::Impl& w, int a, int b) {
  return !(is_kinematic(w, a) && is_kinematic(w, b));
}

bool Dispatcher::needsCollision(const btCollisionObject* a, const btCollisionObject* b) {
  return btCollisionDispatcher::needsCollision(a, b) &&
         rules_collide(*w_, object_id(a), object_id(b));
}

bool Dispatcher::needsResponse(const btCollisionObject* a, const btCollisionObject* b) {
  return btCollisionDispatcher::needsResponse(a, b) &&
         rules_respond(*w_, object_id(a), object_id(b));
}

std::unique_ptr<btOverlapFilterCallback> make_filter(const PhysicsState::Impl* w) {
  return std::make_unique<Filter>(w);
}

void clear_manifolds(PhysicsState::Impl& w, const btCollisionObject* o) {
  for (int i = 0; i < w.dispatcher->getNumManifolds(); ++i) {
    btPersistentManifold* m = w.dispatcher->getManifoldByIndexInternal(i);
    if (m->getBody0() == o || m->getBody1() == o) m->clearManifold();
  }
}

}  // namespace shaker::physics
