#include "app/scene_frames.h"

#include <cmath>
#include <memory>

#include "app/data_paths.h"
#include "render/draw_list.h"
#include "scene/run_scene.h"
#include "scene/sandbox_loop.h"
#include "scene/scene_file.h"
#include "scene/scene_physics.h"
#include "scene/scene_world.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

render::Colour colour_of(const Vec3& c) {
  return render::Colour(float(c.x), float(c.y), float(c.z));
}

render::SolidShape solid_shape(scene::Shape shape) {
  switch (shape) {
    case scene::Shape::kBox:
      return render::SolidShape::kBox;
    case scene::Shape::kSphere:
      return render::SolidShape::kEllipsoid;
    case scene::Shape::kCapsule:
      return render::SolidShape::kCapsule;
    case scene::Shape::kCylinder:
      return render::SolidShape::kCylinder;
    case scene::Shape::kConvexHull:  // drawn as the box of its points
      return render::SolidShape::kBox;
  }
  return render::SolidShape::kBox;
}

// The scene's size (components.h: a sphere's diameter in x; a capsule's diameter x, length y) as
// the solid's box.
Vec3 solid_extent(scene::Shape shape, const Vec3& size) {
  switch (shape) {
    case scene::Shape::kBox:
      return size;
    case scene::Shape::kSphere:
      return Vec3(size.x);
    case scene::Shape::kCapsule:
    case scene::Shape::kCylinder:
      return Vec3(size.x, size.y, size.x);
    case scene::Shape::kConvexHull:
      return size;
  }
  return size;
}

render::Solid solid(const scene::SceneModel& scene, scene::Entity e, scene::Shape shape,
                    const Vec3& size) {
  render::Solid s;
  s.shape = solid_shape(shape);
  s.extent = solid_extent(shape, size);
  s.entity = scene.name_of(e);
  return s;
}

std::vector<render::Solid> scene_solids(const scene::SceneModel& scene) {
  std::vector<render::Solid> out;
  scene.registry.each<scene::PropComponent>([&](scene::Entity e, const scene::PropComponent& p) {
    render::Solid s = solid(scene, e, p.shape, p.size);
    s.centre = p.centre;
    s.rotation = axis_angle({0, 1, 0}, p.facing);
    s.colour = colour_of(p.colour);
    out.push_back(std::move(s));
  });
  // Rigid bodies where they are declared; scene_sequence moves them frame by frame.
  scene.registry.each<scene::RigidBodyComponent>(
      [&](scene::Entity e, const scene::RigidBodyComponent& b) {
        render::Solid s = solid(scene, e, b.shape, b.size);
        s.centre = b.position;
        s.rotation = b.rotation;
        s.colour = colour_of(b.colour);
        s.rigid_body = true;
        out.push_back(std::move(s));
      });
  return out;
}

}  // namespace

DirectedScene direct_scene_file(const std::string& path,
                                const std::vector<std::string>& overrides) {
  return direct_scene(scene::load_scene(path, {styles_dir(), overrides}));
}

DirectedScene direct_scene(scene::SceneModel model) {
  DirectedScene d{std::move(model), {}};
  motion::StyleLibrary styles(styles_dir(), humanoid());
  d.state = scene::prepare_state(d.model);
  script::DirectorOptions o;
  o.fps = d.model.fps;
  scene::run_sandbox(d.model, styles, d.state, o);
  return d;
}

render::FrameSequence scene_sequence(const scene::SceneModel& scene,
                                     const scene::SceneState& state) {
  render::FrameSequence seq;
  seq.fps = scene.fps;
  seq.frame_count = int(std::floor(scene::scene_end(scene, state) * scene.fps + 1e-9)) + 1;
  const std::vector<render::Solid> solids = scene_solids(scene);
  seq.frame = [&scene, &state, solids](int i) {
    render::DrawList d;
    d.time = i / scene.fps;
    d.frame_number = i;
    for (size_t s = 0; s < scene.scripts.size(); ++s) {
      const scene::ActorComponent& a =
          scene.registry.get<scene::ActorComponent>(scene.scripts[s].actor);
      render::Figure f;
      f.model = a.character;
      f.pose = scene::actor_pose(scene, state, int(s), d.time);
      f.colour = colour_of(a.colour);
      f.name = scene.name_of(scene.scripts[s].actor);
      f.entity = f.name;
      d.actors.push_back(std::move(f));
    }
    d.solids = solids;
    for (render::Solid& s : d.solids) {
      if (!s.rigid_body) continue;
      const physics::BodyState b = scene::body_state(scene, state, scene.find(s.entity), d.time);
      s.centre = b.position;
      s.rotation = b.rotation;
    }
    d.show_names = true;
    return d;
  };
  return seq;
}

render::RenderSettings scene_render_settings(const scene::SceneModel& scene, int width,
                                             int height) {
  render::RenderSettings s{width, height};
  scene.registry.each<scene::LightComponent>([&](scene::Entity, const scene::LightComponent& l) {
    s.light = -l.direction;  // the component says where the light travels
    s.light_intensity = l.intensity;
  });
  return s;
}

std::vector<render::Camera> scene_cameras(const scene::SceneModel& scene) {
  std::vector<render::Camera> out;
  scene.registry.each<scene::CameraComponent>(
      [&](scene::Entity e, const scene::CameraComponent& c) {
        render::Camera r;
        r.name = scene.name_of(e);
        r.mode = c.mode == scene::CameraMode::kFixed    ? render::CameraMode::kFixed
                 : c.mode == scene::CameraMode::kFollow ? render::CameraMode::kFrameActor
                                                        : render::CameraMode::kFrameAll;
        r.position = c.position;
        r.target = c.target;
        r.direction = c.direction;
        r.fov_deg = c.fov_deg;
        r.margin = c.margin;
        if (c.mode == scene::CameraMode::kFollow)
          r.actor = scene.registry.get<scene::ActorComponent>(c.actor).script;
        out.push_back(r);
      });
  if (out.empty()) {
    render::Camera wide;
    wide.name = "wide";
    wide.margin = 1.3;
    out.push_back(wide);
  }
  return out;
}

}  // namespace shaker::app
