// A trigger's move-prop (issue 14): a body moved kinematically along a polyline at a speed. Each
// substep places it where the path is at the step's end, moving it there with the velocity that
// covers the step (Bullet's kinematic velocity), so what it meets is pushed as by a moving body;
// the same path and times give the same placements, bit for bit.
#include "core/error.h"
#include "physics/world_impl.h"

namespace shaker::physics {

namespace {

constexpr double kMaxPathSpeed = 100.0;    // m/s
constexpr double kMaxPathPoints = 10000;   // points in one path
constexpr double kMaxPathExtent = 1000.0;  // m from the origin

}  // namespace

Vec3 PropPath::at(double t) const {
  if (t <= times.front()) return points.front();
  for (size_t i = 1; i < points.size(); ++i) {
    if (t > times[i]) continue;
    const double u = (t - times[i - 1]) / (times[i] - times[i - 1]);
    return points[i - 1] + (points[i] - points[i - 1]) * u;
  }
  return points.back();
}

void move_body(PhysicsState& state, int body, std::span<const Vec3> points, double speed) {
  PhysicsState::Impl& w = state.impl();
  if (body < 0 || body >= body_count(state))
    throw Error("move body: no body " + std::to_string(body));
  if (w.holds[body].actor >= 0)
    throw Error("move body: body " + describe_token(w.names[body]) + " is held; release it first");
  if (w.paths[body].moving())
    throw Error("move body: body " + describe_token(w.names[body]) +
                " is moving along a path until " + format_number(w.paths[body].times.back()) +
                " s");
  if (!std::isfinite(speed) || speed <= 0.0 || speed > kMaxPathSpeed)
    throw Error("move body: the speed must be above 0 and at most " + format_number(kMaxPathSpeed) +
                " m/s");
  if (points.empty() || double(points.size()) > kMaxPathPoints)
    throw Error("move body: expected 1 to " + format_number(kMaxPathPoints) + " points");
  PropPath p;
  btRigidBody& b = *w.objects[body];
  p.points.push_back(from_bt(b.getWorldTransform().getOrigin()));
  p.times.push_back(time(state));
  for (const Vec3& q : points) {
    if (!is_finite(q) || glm::length(q) > kMaxPathExtent)
      throw Error("move body: a point must be finite and within " + format_number(kMaxPathExtent) +
                  " m of the origin");
    const double length = glm::length(q - p.points.back());
    if (length == 0.0) continue;  // a repeated point adds no time
    p.points.push_back(q);
    p.times.push_back(p.times.back() + length / speed);
  }
  if (p.points.size() < 2) return;  // already there
  set_kinematic(w, body);
  w.paths[body] = std::move(p);
  clear_manifolds(w, &b);
}

void place_paths(PhysicsState::Impl& w, double t) {
  for (size_t i = 0; i < w.paths.size(); ++i) {
    if (!w.paths[i].moving()) continue;
    btRigidBody& b = *w.objects[i];
    btTransform next = b.getWorldTransform();
    next.setOrigin(to_bt(w.paths[i].at(t)));
    btVector3 linear, angular;
    btTransformUtil::calculateVelocity(b.getWorldTransform(), next, w.dt, linear, angular);
    b.setInterpolationWorldTransform(b.getWorldTransform());
    b.setWorldTransform(next);
    b.setLinearVelocity(linear);
    b.setAngularVelocity(btVector3(0, 0, 0));
  }
}

void end_paths(PhysicsState::Impl& w, double t) {
  for (size_t i = 0; i < w.paths.size(); ++i) {
    if (!w.paths[i].moving() || t < w.paths[i].times.back() - 1e-9) continue;
    w.paths[i] = {};
    set_dynamic(w, int(i));
    w.objects[i]->setLinearVelocity(btVector3(0, 0, 0));
    w.objects[i]->setAngularVelocity(btVector3(0, 0, 0));
  }
}

}  // namespace shaker::physics
