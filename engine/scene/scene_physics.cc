#include "scene/scene_physics.h"

#include <cmath>

#include "scene/run_scene.h"
#include "scene/scene_connections.h"
#include "scene/scene_world.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::scene {

namespace {

struct ShapeKind {
  Shape scene;
  physics::BodyShape physics;
};
constexpr ShapeKind kShapeKinds[] = {{Shape::kBox, physics::BodyShape::kBox},
                                     {Shape::kSphere, physics::BodyShape::kSphere},
                                     {Shape::kCapsule, physics::BodyShape::kCapsule},
                                     {Shape::kCylinder, physics::BodyShape::kCylinder},
                                     {Shape::kConvexHull, physics::BodyShape::kConvexHull}};

physics::BodyShape physics_shape(Shape s) {
  for (const ShapeKind& k : kShapeKinds)
    if (k.scene == s) return k.physics;
  return physics::BodyShape::kBox;
}

physics::BodyDesc body_desc(const std::string& name, const RigidBodyComponent& b) {
  physics::BodyDesc d;
  d.name = name;
  d.shape = {physics_shape(b.shape), b.size, b.points};
  d.mass = b.mass;
  d.pose = {b.position, b.rotation};
  d.velocity = b.velocity;
  d.angular_velocity = b.angular_velocity;
  d.material = {b.friction, b.restitution, b.rolling_friction};
  return d;
}

physics::PropDesc prop_desc(const std::string& name, const PropComponent& p) {
  physics::PropDesc d;
  d.name = name;
  d.shape = {physics_shape(p.shape), p.size, {}};
  d.pose = {p.centre, axis_angle(Vec3(0, 1, 0), p.facing)};
  return d;
}

}  // namespace

physics::PhysicsModel physics_model(const SceneModel& scene) {
  physics::PhysicsModel m;
  scene.registry.each<RigidBodyComponent>([&](Entity e, const RigidBodyComponent& b) {
    m.bodies.push_back(body_desc(scene.name_of(e), b));
  });
  scene.registry.each<PropComponent>(
      [&](Entity e, const PropComponent& p) { m.props.push_back(prop_desc(scene.name_of(e), p)); });
  for (const ActorScript& s : scene.scripts)
    m.actors.push_back(
        {scene.name_of(s.actor), scene.registry.get<ActorComponent>(s.actor).character});
  return m;
}

physics::ProxyDrive final_cut_drive(const SceneModel& scene, const SceneState& state) {
  return [&scene, &state](double t, physics::ActorTransforms& out) {
    for (size_t s = 0; s < scene.scripts.size(); ++s) {
      const CharacterModel& c =
          *scene.registry.get<ActorComponent>(scene.scripts[s].actor).character;
      world_transforms(c, actor_pose(scene, state, int(s), t), out[s]);
    }
  };
}

SceneSimulation simulate_scene(const SceneModel& scene, const SceneState& state,
                               std::span<const physics::Connection> connections) {
  physics::PhysicsState world =
      physics::build_world(physics_model(scene), final_cut_drive(scene, state));
  SceneSimulation out;
  out.bodies = physics::start_trajectories(world, scene.fps);
  out.frames = int(std::floor(scene_end(scene, state) * scene.fps + 1e-9));
  for (int f = 1; f <= out.frames; ++f) {
    const std::vector<physics::ContactEvent> e =
        physics::advance_frame(world, f / scene.fps, connections);
    out.events.insert(out.events.end(), e.begin(), e.end());
    physics::record_frame(world, out.bodies);
  }
  out.steps = physics::step_count(world);
  return out;
}

void simulate_bodies(const SceneModel& scene, SceneState& state) {
  bool any = false;
  scene.registry.each<RigidBodyComponent>([&](Entity, const RigidBodyComponent&) { any = true; });
  if (!any) return;
  SceneBodies b;
  b.connections = planned_connections(scene, state);
  SceneSimulation sim = simulate_scene(scene, state, b.connections);
  b.trajectories = std::move(sim.bodies);
  b.events = std::move(sim.events);
  b.steps = sim.steps;
  state.bodies = std::move(b);
}

}  // namespace shaker::scene
