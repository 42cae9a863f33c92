// build_world: the Bullet world of a model, objects added in their id order (bodies, proxies,
// props, floor) so that every run builds the same world; one thread, the solver's seed reset,
// the overlapping pairs sorted (sandbox.md's determinism list).
#include <algorithm>

#include "core/error.h"
#include "physics/world_impl.h"

namespace shaker::physics {

namespace {

constexpr double kProxyFriction = 0.8;

btRigidBody& add_object(PhysicsState::Impl& w, std::unique_ptr<btCollisionShape> shape, double mass,
                        const btVector3& inertia, const ObjectInfo& info, std::string name) {
  btRigidBody::btRigidBodyConstructionInfo ci(mass, nullptr, shape.get(), inertia);
  auto body = std::make_unique<btRigidBody>(ci);
  body->setUserIndex(int(w.objects.size()));
  w.shapes.push_back(std::move(shape));
  w.objects.push_back(std::move(body));
  w.info.push_back(info);
  w.names.push_back(std::move(name));
  return *w.objects.back();
}

void set_material(btRigidBody& b, const Material& m) {
  b.setFriction(m.friction);
  b.setRestitution(m.restitution);
  b.setRollingFriction(m.rolling_friction);
}

void add_body(PhysicsState::Impl& w, int i) {
  const BodyDesc& d = w.model.bodies[i];
  auto shape = body_shape(d.shape);
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(d.mass, inertia);
  w.inertia.push_back(inertia);
  btRigidBody& b =
      add_object(w, std::move(shape), d.mass, inertia, {ObjectKind::kBody, i, -1, {}}, d.name);
  b.setWorldTransform(to_bt(d.pose));
  b.setInterpolationWorldTransform(b.getWorldTransform());
  b.setLinearVelocity(to_bt(d.velocity));
  b.setAngularVelocity(to_bt(d.angular_velocity));
  set_material(b, d.material);
  // CCD for small fast bodies (sandbox.md): swept sphere 0.2 x the smallest extent.
  const double e = smallest_extent(d.shape);
  b.setCcdMotionThreshold(0.5 * e);
  b.setCcdSweptSphereRadius(0.2 * e);
}

void make_kinematic(btRigidBody& b) {
  b.setCollisionFlags((b.getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                      btCollisionObject::CF_KINEMATIC_OBJECT);
}

void add_proxies(PhysicsState::Impl& w, int a) {
  const ActorDesc& actor = w.model.actors[a];
  w.first_proxy.push_back(int(w.objects.size()));
  for (int p = 0; p < actor.character->bodypart_count(); ++p) {
    const Bodypart& part = actor.character->bodypart(p);
    Transform local;
    local.translation = part.shape.centre;
    btRigidBody& b = add_object(w, proxy_shape(part.shape), 0.0, btVector3(0, 0, 0),
                                {ObjectKind::kProxy, a, p, local}, actor.name + "." + part.name);
    make_kinematic(b);
    b.setFriction(kProxyFriction);
  }
}

void add_statics(PhysicsState::Impl& w) {
  for (size_t i = 0; i < w.model.props.size(); ++i) {
    const PropDesc& p = w.model.props[i];
    btRigidBody& b = add_object(w, body_shape(p.shape), 0.0, btVector3(0, 0, 0),
                                {ObjectKind::kProp, int(i), -1, {}}, p.name);
    b.setWorldTransform(to_bt(p.pose));
    set_material(b, p.material);
  }
  if (!w.model.floor) return;
  btRigidBody& f = add_object(w, std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0.0), 0.0,
                              btVector3(0, 0, 0), {ObjectKind::kFloor, 0, -1, {}}, kFloorName);
  set_material(f, w.model.floor_material);
}

void make_world(PhysicsState::Impl& w) {
  w.config = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<Dispatcher>(w.config.get(), &w);
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  w.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  w.solver->reset();
  w.filter = make_filter(&w);
  w.broadphase->getOverlappingPairCache()->setOverlapFilterCallback(w.filter.get());
  w.world = std::make_unique<btDiscreteDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(),
                                                      w.solver.get(), w.config.get());
  w.world->setGravity(to_bt(w.model.gravity));
  w.world->getDispatchInfo().m_deterministicOverlappingPairs = true;
  // Penetration is always pushed out by the split-impulse pass, never by a velocity bias, so a
  // bounce keeps the height its restitution gives and a resting body gains no energy.
  w.world->getSolverInfo().m_splitImpulse = 1;
  w.world->getSolverInfo().m_splitImpulsePenetrationThreshold = 0.0;
  // The split pass adds no energy, so it may push out hard: a box slid along the floor sinks
  // 1 mm instead of 5.
  w.world->getSolverInfo().m_erp2 = 0.8;
}

void actor_modes(PhysicsState::Impl& w) {
  const int n = int(w.model.actors.size());
  w.modes.assign(n, std::vector<PairMode>(n, PairMode::kIgnore));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) w.modes[a][b] = pair_mode(w.model, a, b);
}

}  // namespace

PhysicsState::PhysicsState(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PhysicsState::PhysicsState(PhysicsState&&) noexcept = default;
PhysicsState& PhysicsState::operator=(PhysicsState&&) noexcept = default;
PhysicsState::~PhysicsState() = default;

PhysicsState build_world(const PhysicsModel& model, ProxyDrive drive) {
  validate(model);
  if (!model.actors.empty() && !drive)
    throw Error("physics: the model has actors but no drive for their proxies");
  auto w = std::make_unique<PhysicsState::Impl>();
  w->model = model;
  w->drive = std::move(drive);
  w->dt = 1.0 / model.step_hz;
  make_world(*w);
  actor_modes(*w);
  for (int i = 0; i < int(model.bodies.size()); ++i) add_body(*w, i);
  for (int a = 0; a < int(model.actors.size()); ++a) add_proxies(*w, a);
  add_statics(*w);
  for (auto& o : w->objects) {
    w->world->addRigidBody(o.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (o->isKinematicObject()) o->setActivationState(DISABLE_DEACTIVATION);
  }
  w->holds.assign(model.bodies.size(), {});
  w->gaps.assign(model.bodies.size(), {});
  w->paths.assign(model.bodies.size(), {});
  w->drive_out.resize(model.actors.size());
  for (size_t a = 0; a < model.actors.size(); ++a)
    w->drive_out[a].assign(model.actors[a].character->bodypart_count(), Transform{});
  PhysicsState state(std::move(w));
  set_proxy_drive(state, state.impl().drive);
  return state;
}

double time(const PhysicsState& s) { return double(s.impl().steps) * s.impl().dt; }
long step_count(const PhysicsState& s) { return s.impl().steps; }
const PhysicsModel& model(const PhysicsState& s) { return s.impl().model; }
int body_count(const PhysicsState& s) { return int(s.impl().model.bodies.size()); }
const std::vector<Contact>& touching(const PhysicsState& s) { return s.impl().touching; }
const std::vector<std::string>& object_names(const PhysicsState& s) { return s.impl().names; }

int body_index(const PhysicsState& s, std::string_view name) {
  const auto& bodies = s.impl().model.bodies;
  std::vector<std::string> names;
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == name) return int(i);
    names.push_back(bodies[i].name);
  }
  throw Error("unknown body " + describe_token(name) + did_you_mean(name, names));
}

BodyState body_state(const PhysicsState& s, int body) {
  const btRigidBody& b = *s.impl().objects.at(body);
  const Transform t = from_bt(b.getWorldTransform());
  return {t.translation, t.rotation, from_bt(b.getLinearVelocity()),
          from_bt(b.getAngularVelocity())};
}

std::optional<std::pair<int, int>> holder(const PhysicsState& s, int body) {
  const Hold& h = s.impl().holds.at(body);
  if (h.actor < 0) return std::nullopt;
  return std::make_pair(h.actor, h.bodypart);
}

}  // namespace shaker::physics
