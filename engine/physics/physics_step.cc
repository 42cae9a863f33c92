// The stages of one fixed step: drive the proxies and held bodies, step Bullet, collect what
// touches, open release gaps. Time is steps x dt, never a running sum, so it never drifts.
#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "physics/world_impl.h"

namespace shaker::physics {

namespace {

// A point closer than this to the other surface touches (Bullet's resting contacts hover about
// zero distance; without a slop a resting ball would begin and end every few substeps), and so
// does any point with an applied impulse.
constexpr double kTouchSlop = 1e-3;  // m
// One advance_frame covers at most this much time, so a bad frame time cannot hang the loop.
constexpr double kMaxAdvance = 60.0;  // s

void evaluate_drive(PhysicsState::Impl& w, double t, ActorTransforms& out) {
  if (w.model.actors.empty()) return;
  w.drive(t, out);
  for (size_t a = 0; a < out.size(); ++a) {
    const CharacterModel& c = *w.model.actors[a].character;
    if (int(out[a].size()) != c.bodypart_count())
      throw Error("physics: the drive gave " + std::to_string(out[a].size()) +
                  " transforms for actor " + describe_token(w.model.actors[a].name) +
                  ", expected " + std::to_string(c.bodypart_count()));
    for (int p = 0; p < c.bodypart_count(); ++p) {
      Transform& tr = out[a][p];
      if (!is_finite(tr.translation) || !is_finite(tr.rotation) || glm::length(tr.rotation) < 0.5)
        throw Error("physics: the drive gave a non-finite transform for " + w.model.actors[a].name +
                    "." + c.bodypart(p).name + " at t = " + format_number(t));
      tr.rotation = glm::normalize(tr.rotation);
    }
  }
}

// Moves a kinematic object to `to`; with `keep_velocity` false it arrives at rest (a new drive).
void move_kinematic(PhysicsState::Impl& w, btRigidBody& b, const Transform& to,
                    bool keep_velocity) {
  const btTransform next = to_bt(to);
  const btTransform from = keep_velocity ? b.getWorldTransform() : next;
  btVector3 linear, angular;
  btTransformUtil::calculateVelocity(from, next, w.dt, linear, angular);
  b.setInterpolationWorldTransform(from);
  b.setWorldTransform(next);
  b.setLinearVelocity(linear);
  b.setAngularVelocity(angular);
}

void place_kinematics(PhysicsState::Impl& w, bool keep_velocity) {
  for (size_t a = 0; a < w.drive_out.size(); ++a)
    for (size_t p = 0; p < w.drive_out[a].size(); ++p) {
      const int id = w.first_proxy[a] + int(p);
      move_kinematic(w, *w.objects[id], w.drive_out[a][p] * w.info[id].local, keep_velocity);
    }
  for (size_t i = 0; i < w.holds.size(); ++i) {
    const Hold& h = w.holds[i];
    if (h.actor < 0) continue;
    move_kinematic(w, *w.objects[i], w.drive_out[h.actor][h.bodypart] * h.offset, keep_velocity);
  }
}

btVector3 velocity_at(const PhysicsState::Impl& w, int id, const btVector3& point) {
  const btRigidBody& b = *w.objects[id];
  return w.pre_linear[id] + w.pre_angular[id].cross(point - b.getCenterOfMassPosition());
}

void add_manifold(const PhysicsState::Impl& w, const btPersistentManifold& m,
                  std::map<std::pair<int, int>, std::pair<Contact, double>>& pairs) {
  const int i0 = object_id(m.getBody0()), i1 = object_id(m.getBody1());
  if (!rules_collide(w, i0, i1)) return;  // a manifold left from before a grasp or release
  double impulse = 0.0, deepest = kTouchSlop;
  const btManifoldPoint* best = nullptr;
  for (int j = 0; j < m.getNumContacts(); ++j) {
    const btManifoldPoint& pt = m.getContactPoint(j);
    // A point the solver pushed on touched within the step, wherever the step left it: a fast
    // body stopped and sent back in one step ends it centimetres from what it struck.
    if (pt.getDistance() >= kTouchSlop && !(pt.getAppliedImpulse() > 0.0)) continue;
    impulse += pt.getAppliedImpulse();
    if (pt.getDistance() < deepest || !best) {
      deepest = pt.getDistance();
      best = &pt;
    }
  }
  if (!best) return;
  Contact c;
  c.a = std::min(i0, i1);
  c.b = std::max(i0, i1);
  const btVector3 point = 0.5 * (best->getPositionWorldOnA() + best->getPositionWorldOnB());
  c.point = from_bt(point);
  // Bullet's normal on B points from B towards A.
  c.normal = from_bt(best->m_normalWorldOnB) * (i0 == c.a ? 1.0 : -1.0);
  c.impulse = impulse;
  c.speed = (velocity_at(w, i0, point) - velocity_at(w, i1, point)).length();
  c.depth = std::max(0.0, -deepest);
  auto [it, fresh] = pairs.try_emplace({c.a, c.b}, c, deepest);
  if (fresh) return;
  it->second.first.impulse += impulse;
  if (deepest < it->second.second) {
    const double total = it->second.first.impulse;
    it->second = {c, deepest};
    it->second.first.impulse = total;
  }
}

void collect_contacts(PhysicsState::Impl& w) {
  std::map<std::pair<int, int>, std::pair<Contact, double>> pairs;
  for (int i = 0; i < w.dispatcher->getNumManifolds(); ++i)
    add_manifold(w, *w.dispatcher->getManifoldByIndexInternal(i), pairs);
  w.touching.clear();
  for (const auto& [key, value] : pairs) w.touching.push_back(value.first);
}

// Whether the body's box, widened by kReleaseClearance, still meets the releasing bodypart's:
// measured from the hand's centre, a follow-through's fingers would reach the ball again.
bool near_releasing_part(const PhysicsState::Impl& w, int body, const ReleaseGap& g) {
  btVector3 body_lo, body_hi, part_lo, part_hi;
  w.objects[body]->getCollisionShape()->getAabb(w.objects[body]->getWorldTransform(), body_lo,
                                                body_hi);
  const btRigidBody& part = *w.objects[w.first_proxy[g.actor] + g.bodypart];
  part.getCollisionShape()->getAabb(part.getWorldTransform(), part_lo, part_hi);
  const btVector3 clearance(kReleaseClearance, kReleaseClearance, kReleaseClearance);
  return TestAabbAgainstAabb2(body_lo - clearance, body_hi + clearance, part_lo, part_hi);
}

void close_release_gaps(PhysicsState::Impl& w) {
  for (size_t i = 0; i < w.gaps.size(); ++i) {
    ReleaseGap& g = w.gaps[i];
    if (g.actor < 0 || near_releasing_part(w, int(i), g)) continue;
    g.actor = -1;
    clear_manifolds(w, w.objects[i].get());
  }
}

// Bullet has no failure report; a body thrown out of range shows as a non-finite state.
void check_finite_bodies(const PhysicsState::Impl& w) {
  for (size_t i = 0; i < w.model.bodies.size(); ++i) {
    const btRigidBody& b = *w.objects[i];
    if (!is_finite(from_bt(b.getWorldTransform().getOrigin())) ||
        !is_finite(from_bt(b.getLinearVelocity())) || !is_finite(from_bt(b.getAngularVelocity())))
      throw Error("physics: body " + describe_token(w.names[i]) +
                  " left the finite range at t = " + format_number(double(w.steps) * w.dt));
  }
}

void save_velocities(PhysicsState::Impl& w) {
  w.pre_linear.resize(w.objects.size());
  w.pre_angular.resize(w.objects.size());
  for (size_t i = 0; i < w.objects.size(); ++i) {
    w.pre_linear[i] = w.objects[i]->getLinearVelocity();
    w.pre_angular[i] = w.objects[i]->getAngularVelocity();
  }
}

// The connections whose time rounds to the coming step's start.
void connect_due(PhysicsState& state, std::span<const Connection> schedule) {
  const PhysicsState::Impl& w = state.impl();
  for (const Connection& c : schedule) {
    if (c.t < -0.5 * w.dt || std::llround(c.t / w.dt) != w.steps) continue;
    if (c.kind == ConnectionKind::kGrasp)
      grasp(state, c.grasp);
    else
      release(state, c.grasp.body);
  }
}

}  // namespace

void set_proxy_drive(PhysicsState& state, ProxyDrive drive) {
  PhysicsState::Impl& w = state.impl();
  if (!w.model.actors.empty() && !drive) throw Error("physics: an empty proxy drive");
  w.drive = std::move(drive);
  evaluate_drive(w, time(state), w.drive_out);
  place_kinematics(w, false);
}

void drive_proxies(PhysicsState& state, double t) {
  PhysicsState::Impl& w = state.impl();
  evaluate_drive(w, t, w.drive_out);
  place_kinematics(w, true);
  place_paths(w, t);
}

void step(PhysicsState& state) {
  PhysicsState::Impl& w = state.impl();
  drive_proxies(state, double(w.steps + 1) * w.dt);
  save_velocities(w);
  w.world->stepSimulation(w.dt, 0, w.dt);  // exactly one step of dt
  ++w.steps;
  end_paths(w, time(state));
  check_finite_bodies(w);
  collect_contacts(w);
  close_release_gaps(w);
}

std::vector<ContactEvent> advance_frame(PhysicsState& state, double frame_t,
                                        std::span<const Connection> schedule) {
  PhysicsState::Impl& w = state.impl();
  if (!std::isfinite(frame_t)) throw Error("physics: a frame time is not finite");
  if (frame_t > time(state) + kMaxAdvance)
    throw Error("physics: frame time " + format_number(frame_t) + " is over " +
                format_number(kMaxAdvance) + " s beyond the world's time " +
                format_number(time(state)));
  for (const Connection& c : schedule)
    if (!std::isfinite(c.t)) throw Error("physics: a connection's time is not finite");
  const std::vector<Contact> before = w.touching;
  std::vector<SubstepContacts> substeps;
  while (time(state) < frame_t - 0.5 * w.dt) {
    connect_due(state, schedule);
    step(state);
    substeps.push_back({time(state), w.touching});
  }
  return merge_frame(before, substeps, frame_t, w.model.persist_events, w.names);
}

}  // namespace shaker::physics
