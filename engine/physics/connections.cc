// Connections (thesis 7.2.2): a grasp makes the body kinematic and carries it with the hand
// (sticky hands, no fingers); a release makes it dynamic again with the hand's velocity at that
// instant, as the drive gives it, and lets Bullet fly it.
#include "core/error.h"
#include "physics/world_impl.h"

namespace shaker::physics {

namespace {

// The central difference of the drive over +-kVelocityStep about the release time: well inside
// a frame of the final-cut, so it is that frame's interpolation's velocity.
constexpr double kVelocityStep = 1e-4;  // s

int actor_index(const PhysicsState::Impl& w, std::string_view name, const char* call) {
  std::vector<std::string> names;
  for (size_t a = 0; a < w.model.actors.size(); ++a) {
    if (w.model.actors[a].name == name) return int(a);
    names.push_back(w.model.actors[a].name);
  }
  throw Error(std::string(call) + ": unknown actor " + describe_token(name) +
              did_you_mean(name, names));
}

int body_of(const PhysicsState& state, std::string_view name, const char* call) {
  try {
    return body_index(state, name);
  } catch (const Error& e) {
    throw Error(std::string(call) + ": " + e.what());
  }
}

// The bodypart's linear velocity at its frame's origin and its angular velocity, at t.
std::pair<Vec3, Vec3> bodypart_velocity(PhysicsState::Impl& w, int actor, int part, double t) {
  ActorTransforms before = w.drive_out, after = w.drive_out;
  w.drive(t - kVelocityStep, before);
  w.drive(t + kVelocityStep, after);
  const Transform& x0 = before[actor][part];
  const Transform& x1 = after[actor][part];
  const Vec3 linear = (x1.translation - x0.translation) / (2.0 * kVelocityStep);
  const Quat turn = glm::normalize(x1.rotation) * glm::inverse(glm::normalize(x0.rotation));
  const Vec3 angular = quat_log(canonical(turn)) / (2.0 * kVelocityStep);
  if (!is_finite(linear) || !is_finite(angular))
    throw Error("release: the drive's velocity is not finite");
  return {linear, angular};
}

}  // namespace

void set_dynamic(PhysicsState::Impl& w, int body) {
  btRigidBody& b = *w.objects[body];
  b.setCollisionFlags(b.getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
  b.setMassProps(w.model.bodies[body].mass, w.inertia[body]);
  b.updateInertiaTensor();
  b.forceActivationState(ACTIVE_TAG);
  b.setDeactivationTime(0.0);
}

void set_kinematic(PhysicsState::Impl& w, int body) {
  btRigidBody& b = *w.objects[body];
  b.setMassProps(0.0, btVector3(0, 0, 0));
  b.setCollisionFlags((b.getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                      btCollisionObject::CF_KINEMATIC_OBJECT);
  b.updateInertiaTensor();
  b.forceActivationState(DISABLE_DEACTIVATION);
}

void grasp(PhysicsState& state, const Grasp& g) {
  PhysicsState::Impl& w = state.impl();
  const int body = body_of(state, g.body, "grasp");
  const int actor = actor_index(w, g.actor, "grasp");
  int part = 0;
  try {
    part = w.model.actors[actor].character->bodypart_index(g.bodypart);
  } catch (const Error& e) {
    throw Error(std::string("grasp: ") + e.what());
  }
  const Hold& held = w.holds[body];
  if (held.actor >= 0)
    throw Error("grasp: body " + describe_token(g.body) + " is held by " +
                w.names[w.first_proxy[held.actor] + held.bodypart] + "; release it first");
  const Transform hand = w.drive_out[actor][part];
  const Transform now = from_bt(w.objects[body]->getWorldTransform());
  Transform offset;
  if (g.offset) {
    offset = *g.offset;
    if (!is_finite(offset.translation) || !is_finite(offset.rotation) ||
        std::abs(glm::length(offset.rotation) - 1.0) > 1e-6)
      throw Error("grasp: the offset of " + describe_token(g.body) +
                  " is not a finite rigid transform");
  } else {
    const Quat inv = glm::inverse(hand.rotation);
    offset = {inv * (now.translation - hand.translation), glm::normalize(inv * now.rotation)};
  }
  set_kinematic(w, body);
  w.holds[body] = {actor, part, offset};
  w.paths[body] = {};  // a hand takes it off its path
  w.gaps[body] = {};
  btRigidBody& b = *w.objects[body];
  b.setWorldTransform(to_bt(hand * offset));
  b.setInterpolationWorldTransform(b.getWorldTransform());
  b.setLinearVelocity(btVector3(0, 0, 0));
  b.setAngularVelocity(btVector3(0, 0, 0));
  clear_manifolds(w, &b);
}

void release(PhysicsState& state, std::string_view name) {
  PhysicsState::Impl& w = state.impl();
  const int body = body_of(state, name, "release");
  const Hold h = w.holds[body];
  if (h.actor < 0) throw Error("release: body " + describe_token(name) + " is not held");
  const auto [linear, angular] = bodypart_velocity(w, h.actor, h.bodypart, time(state));
  btRigidBody& b = *w.objects[body];
  const Vec3 hand = w.drive_out[h.actor][h.bodypart].translation;
  const Vec3 at = from_bt(b.getWorldTransform().getOrigin());
  w.holds[body] = {};
  set_dynamic(w, body);
  b.setInterpolationWorldTransform(b.getWorldTransform());
  b.setLinearVelocity(to_bt(linear + glm::cross(angular, at - hand)));
  b.setAngularVelocity(to_bt(angular));
  w.gaps[body] = {h.actor, h.bodypart};
  clear_manifolds(w, &b);
}

}  // namespace shaker::physics
