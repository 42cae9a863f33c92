#include "scene/trigger_loop.h"

#include "scene/run_scene.h"
#include "scene/scene_world.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::scene {

namespace {

// Where NAME or ACTOR.BODYPART is at t (an actor alone: its root bodypart).
Vec3 entity_position(const SceneModel& scene, const SceneState& state, const std::string& name,
                     double t) {
  const size_t dot = name.find('.');
  const Entity e = scene.find(name.substr(0, dot));
  if (scene.registry.has<ActorComponent>(e)) {
    const ActorComponent& a = scene.registry.get<ActorComponent>(e);
    const int part =
        dot == std::string::npos ? 0 : a.character->find_bodypart(name.substr(dot + 1));
    return world_point(*a.character, actor_pose(scene, state, a.script, t), part, Vec3(0.0));
  }
  if (scene.registry.has<RigidBodyComponent>(e)) return body_position(scene, state, e, t);
  return scene.registry.get<PropComponent>(e).centre;
}

}  // namespace

FrameFacts kinematic_facts(const SceneModel& scene, const SceneState& state, double t, double dt) {
  FrameFacts f;
  f.time = t;
  f.key_times = key_time_facts(scene, state, t - dt, t);
  for (const Trigger& trigger : scene.triggers) {
    for (const ConditionGroup& g : trigger.any) {
      for (const Condition& c : g.all) {
        if (c.entity.empty()) continue;
        bool known = false;
        for (const EntityFact& e : f.entities) known = known || e.name == c.entity;
        if (known) continue;
        const Vec3 now = entity_position(scene, state, c.entity, t);
        const Vec3 before = entity_position(scene, state, c.entity, t - dt);
        f.entities.push_back({c.entity, now, glm::length(now - before) / dt});
      }
    }
  }
  return f;
}

TriggerLog run_triggers(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                        const script::DirectorOptions& options) {
  TriggerLog log;
  if (scene.triggers.empty()) return log;
  TriggerState triggers = prepare_triggers(scene.triggers);
  const double dt = 1.0 / options.fps;
  for (int frame = 0; frame * dt <= scene_end(scene, state) + 1e-9; ++frame) {
    const FrameFacts facts = kinematic_facts(scene, state, frame * dt, dt);
    const std::vector<FiredTrigger> fired = evaluate_triggers(scene.triggers, facts, triggers);
    if (fired.empty()) continue;
    const std::vector<ScriptEditRecord> edits =
        apply_trigger_actions(scene, fired, facts.time, styles, state, options);
    log.fired.insert(log.fired.end(), fired.begin(), fired.end());
    log.edits.insert(log.edits.end(), edits.begin(), edits.end());
  }
  return log;
}

}  // namespace shaker::scene
