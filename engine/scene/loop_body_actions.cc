#include "scene/loop_body_actions.h"

#include <algorithm>

#include "core/error.h"
#include "scene/scene_world.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::scene {

namespace {

std::string hand_bodypart(const std::string& hand) { return hand == "left" ? "L_Hand" : "R_Hand"; }
std::string palm_handle(const std::string& hand) { return hand_bodypart(hand) + ".palm"; }

// The palm of the hand at t, where the actor's final-cut (its proxies' drive) puts it.
Vec3 palm_at(const SceneModel& scene, const SceneState& state, const TriggerAction& a, double t) {
  const CharacterModel& m =
      *scene.registry.get<ActorComponent>(scene.scripts[size_t(a.actor_script)].actor).character;
  const Handle& h = m.handle(palm_handle(a.hand));
  return world_point(m, actor_pose(scene, state, a.actor_script, t), h.bodypart, h.point);
}

void grasp_body(const SceneModel& scene, const SceneState& state, const TriggerAction& a, double t,
                physics::PhysicsState& world, std::vector<physics::Connection>& made) {
  const int body = physics::body_index(world, a.body);
  const double gap = physics::surface_distance(world, body, palm_at(scene, state, a, t));
  if (gap > kTriggerGraspReach)
    throw Error("grasp: " + a.actor + "'s " + a.hand + " palm is " + format_number(gap) +
                " m from '" + a.body + "', beyond the " + format_number(kTriggerGraspReach) +
                " m a grasp reaches");
  physics::Connection c;
  c.t = t;
  c.kind = physics::ConnectionKind::kGrasp;
  c.grasp = {a.body, a.actor, hand_bodypart(a.hand), std::nullopt};
  physics::grasp(world, c.grasp);
  made.push_back(c);
}

void release_body(const SceneModel& scene, const TriggerAction& a, double t,
                  physics::PhysicsState& world, std::vector<physics::Connection>& made) {
  const CharacterModel& m =
      *scene.registry.get<ActorComponent>(scene.scripts[size_t(a.actor_script)].actor).character;
  const std::pair<int, int> hand{a.actor_script, m.find_bodypart(hand_bodypart(a.hand))};
  for (int b = 0; b < physics::body_count(world); ++b) {
    if (physics::holder(world, b) != hand) continue;
    physics::Connection c;
    c.t = t;
    c.kind = physics::ConnectionKind::kRelease;
    c.grasp.body = physics::model(world).bodies[size_t(b)].name;
    physics::release(world, c.grasp.body);
    made.push_back(c);
  }
}

// m/s: the action's speed, or its path's length from `from` over its duration.
double move_speed(const TriggerAction& a, const Vec3& from) {
  if (!a.duration) return a.speed;
  double length = 0.0;
  Vec3 at = from;
  for (const Vec3& p : a.path) {
    length += glm::length(p - at);
    at = p;
  }
  return std::max(length, 1e-9) / *a.duration;
}

void apply_one(const SceneModel& scene, const SceneState& state, const TriggerAction& a, double t,
               physics::PhysicsState& world, std::vector<physics::Connection>& made) {
  switch (a.kind) {
    case TriggerActionKind::kSetVelocity:
      physics::set_body_velocity(world, physics::body_index(world, a.body), a.velocity,
                                 a.angular_velocity);
      break;
    case TriggerActionKind::kApplyImpulse: {
      const int b = physics::body_index(world, a.body);
      physics::apply_impulse(world, b, a.impulse,
                             a.point.value_or(physics::body_state(world, b).position));
      break;
    }
    case TriggerActionKind::kMoveProp: {
      const int b = physics::body_index(world, a.body);
      physics::move_body(world, b, a.path, move_speed(a, physics::body_state(world, b).position));
      break;
    }
    case TriggerActionKind::kGrasp:
      grasp_body(scene, state, a, t, world, made);
      break;
    case TriggerActionKind::kRelease:
      release_body(scene, a, t, world, made);
      break;
    default:
      break;  // script edits: scene_triggers.h
  }
}

}  // namespace

void apply_body_actions(const SceneModel& scene, const SceneState& state,
                        std::span<const FiredTrigger> fired, double t, physics::PhysicsState& world,
                        std::vector<physics::Connection>& made) {
  for (const FiredTrigger& f : fired) {
    for (const TriggerAction& a : f.actions) {
      try {
        apply_one(scene, state, a, t, world, made);
      } catch (const Error& e) {
        throw Error(a.where, "trigger '" + f.name + "' at " + format_number(t) + " s: " + e.what());
      }
    }
  }
}

}  // namespace shaker::scene
