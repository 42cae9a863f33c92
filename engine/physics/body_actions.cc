// What triggers do to bodies (issue 14: set a velocity, apply an impulse) and the distance a
// grasp's tolerance is measured by; each wakes the body so a sleeping one responds.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "core/error.h"
#include "physics/world_impl.h"

namespace shaker::physics {

namespace {

constexpr double kMaxImpulse = 1e4;  // N s

btRigidBody& free_body(PhysicsState& state, int body, const char* call) {
  PhysicsState::Impl& w = state.impl();
  if (body < 0 || body >= body_count(state))
    throw Error(std::string(call) + ": no body " + std::to_string(body));
  if (w.holds[body].actor >= 0)
    throw Error(std::string(call) + ": body " + describe_token(w.names[body]) +
                " is held; release it first");
  if (w.paths[body].moving())
    throw Error(std::string(call) + ": body " + describe_token(w.names[body]) +
                " is moving along a path until " + format_number(w.paths[body].times.back()) +
                " s");
  return *w.objects[body];
}

void check_vector(const Vec3& v, double max, const char* call, const char* what) {
  if (!is_finite(v) || glm::length(v) > max)
    throw Error(std::string(call) + ": the " + what + " must be finite and at most " +
                format_number(max));
}

}  // namespace

void set_body_velocity(PhysicsState& state, int body, const Vec3& linear, const Vec3& angular) {
  btRigidBody& b = free_body(state, body, "set velocity");
  check_vector(linear, 1e3, "set velocity", "velocity");
  check_vector(angular, 1e3, "set velocity", "angular velocity");
  b.setLinearVelocity(to_bt(linear));
  b.setAngularVelocity(to_bt(angular));
  b.activate(true);
}

void apply_impulse(PhysicsState& state, int body, const Vec3& impulse, const Vec3& point) {
  btRigidBody& b = free_body(state, body, "apply impulse");
  check_vector(impulse, kMaxImpulse, "apply impulse", "impulse");
  check_vector(point, 1e6, "apply impulse", "point");
  b.applyImpulse(to_bt(impulse), to_bt(point) - b.getCenterOfMassPosition());
  b.activate(true);
}

double surface_distance(const PhysicsState& state, int body, const Vec3& point) {
  const PhysicsState::Impl& w = state.impl();
  if (body < 0 || body >= body_count(state))
    throw Error("surface distance: no body " + std::to_string(body));
  if (!is_finite(point)) throw Error("surface distance: the point is not finite");
  const btRigidBody& b = *w.objects[body];
  btSphereShape probe(0.0);
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&probe, static_cast<const btConvexShape*>(b.getCollisionShape()), &simplex,
                        &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput in;
  in.m_transformA = btTransform(btQuaternion::getIdentity(), to_bt(point));
  in.m_transformB = b.getWorldTransform();
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  if (!out.m_hasResult) throw Error("surface distance: no result for " + w.names[body]);
  return out.m_distance;
}

}  // namespace shaker::physics
