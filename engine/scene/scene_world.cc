#include "scene/scene_world.h"

#include <algorithm>

#include "skeleton/forward_kinematics.h"

namespace shaker::scene {

physics::BodyState body_state(const SceneModel& scene, const SceneState& state, Entity body,
                              double t) {
  const RigidBodyComponent& b = scene.registry.get<RigidBodyComponent>(body);
  if (state.bodies) {
    for (const physics::BodyTrajectory& tr : state.bodies->trajectories)
      if (tr.name == scene.name_of(body)) return tr.at(t);
  }
  return {b.position, b.rotation, b.velocity, b.angular_velocity};
}

Vec3 body_position(const SceneModel& scene, const SceneState& state, Entity body, double t) {
  return body_state(scene, state, body, t).position;
}

Pose actor_pose(const SceneModel& scene, const SceneState& state, int s, double t) {
  const ActorRun* run = size_t(s) < state.actors.size() ? &state.actors[size_t(s)] : nullptr;
  const script::ActorModel& actor = scene.scripts[size_t(s)].script.actor;
  Pose p = script::start_pose(actor);
  if (run && run->director.final_cut) {
    const Clip& clip = *run->director.final_cut->clip;
    clip.pose(clip.interval().clamp(t), p);
  }
  return p;
}

std::optional<Vec3> SceneWorld::actor_handle(std::string_view actor, std::string_view handle,
                                             double t) const {
  const Entity e = scene_.find(actor);
  if (e == kNoEntity || !scene_.registry.has<ActorComponent>(e)) return std::nullopt;
  const ActorComponent& a = scene_.registry.get<ActorComponent>(e);
  for (const Handle& h : a.character->handles()) {
    if (h.name != handle) continue;
    return world_point(*a.character, actor_pose(scene_, state_, a.script, t), h.bodypart, h.point);
  }
  return std::nullopt;
}

std::optional<Vec3> SceneWorld::rigid_body(std::string_view body, double t) const {
  const size_t dot = body.find('.');
  const std::string_view name = body.substr(0, dot);
  const bool top = dot != std::string_view::npos;
  if (top && body.substr(dot + 1) != "top") return std::nullopt;
  const Entity e = scene_.find(name);
  if (e == kNoEntity) return std::nullopt;
  if (scene_.registry.has<PropComponent>(e)) {
    const PropComponent& p = scene_.registry.get<PropComponent>(e);
    return p.centre + Vec3(0.0, top ? 0.5 * p.size.y : 0.0, 0.0);
  }
  if (scene_.registry.has<RigidBodyComponent>(e)) {
    const RigidBodyComponent& b = scene_.registry.get<RigidBodyComponent>(e);
    return body_position(scene_, state_, e, t) + Vec3(0.0, top ? 0.5 * b.size.y : 0.0, 0.0);
  }
  return std::nullopt;
}

std::optional<double> SceneWorld::rigid_body_below(std::string_view body) const {
  const Entity e = scene_.find(body);
  if (e == kNoEntity || !scene_.registry.has<RigidBodyComponent>(e)) return std::nullopt;
  const RigidBodyComponent& b = scene_.registry.get<RigidBodyComponent>(e);
  if (b.shape == Shape::kSphere) return 0.5 * b.size.x;
  if (b.shape != Shape::kConvexHull) return 0.5 * b.size.y;
  double low = 0.0;
  for (const Vec3& p : b.points) low = std::min(low, p.y);
  return -low;
}

std::vector<std::string> SceneWorld::actor_names() const {
  std::vector<std::string> out;
  for (const ActorScript& s : scene_.scripts) out.push_back(scene_.name_of(s.actor));
  return out;
}

std::vector<std::string> SceneWorld::rigid_body_names() const {
  std::vector<std::string> out;
  auto add = [&](Entity e) {
    out.push_back(scene_.name_of(e));
    out.push_back(scene_.name_of(e) + ".top");
  };
  scene_.registry.each<PropComponent>([&](Entity e, const PropComponent&) { add(e); });
  scene_.registry.each<RigidBodyComponent>([&](Entity e, const RigidBodyComponent&) { add(e); });
  return out;
}

}  // namespace shaker::scene
