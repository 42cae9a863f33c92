// `shaker bench sandbox [--stress] [--scene FILE]`: a scene directed (not timed), then its
// sandbox loop timed: the world built from the scene and stepped at 240 Hz to the scene's end,
// every actor's final-cut driving its proxies, contacts merged per frame, every body recorded,
// the triggers evaluated and carried out.
// The default scene is scenes/balls-at-a-box.toml when it exists, else scenes/reach.toml with
// a stack of crates on the table and balls dropped beside it. --stress: 10 copies of the scene,
// 3 m apart, each with 10 bodies (10 actors, 100 bodies when the scene has one actor).
// Timed: the sandbox loop (scene/sandbox_loop.h's run_loop: the simulation, the triggers, their
// re-syntheses), from the scene directed and its flights predicted (not timed). The stress
// copies keep the actors and bodies, not the triggers (their names would need the suffix).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "app/bench_timing.h"
#include "app/cli_options.h"
#include "app/data_paths.h"
#include "core/error.h"
#include "scene/run_scene.h"
#include "scene/sandbox_loop.h"
#include "scene/scene_file.h"
#include "scene/scene_physics.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

constexpr double kCopySpacing = 3.0;  // m between copies, along x
constexpr int kStressCopies = 10;
constexpr int kBodiesPerCopy = 10;

void add_body(scene::SceneModel& m, const std::string& name, scene::Shape shape, const Vec3& size,
              const Vec3& at) {
  const scene::Entity e = m.registry.create();
  m.registry.add(e, scene::Named{name});
  scene::RigidBodyComponent b;
  b.shape = shape;
  b.size = size;
  b.mass = shape == scene::Shape::kSphere ? 0.2 : 0.5;
  b.position = at;
  b.restitution = 0.3;
  m.registry.add(e, b);
}

// Crates stacked on the first prop's top, balls dropped in front of it, until `count` bodies.
void add_bench_bodies(scene::SceneModel& m, const std::string& suffix, const Vec3& shift,
                      int count) {
  Vec3 top(0.0, 0.0, 0.8);
  m.registry.each<scene::PropComponent>([&](scene::Entity, const scene::PropComponent& p) {
    if (top.y == 0.0) top = p.centre + Vec3(0.0, 0.5 * p.size.y, 0.0);
  });
  for (int i = 0; i < count; ++i) {
    const std::string k = std::to_string(i) + suffix;
    if (i % 2 == 0)
      add_body(m, "crate" + k, scene::Shape::kBox, Vec3(0.12),
               top + shift + Vec3(-0.1 + 0.05 * (i % 4), 0.061 + 0.125 * (i / 2), -0.1));
    else
      add_body(m, "ball" + k, scene::Shape::kSphere, Vec3(0.1),
               top + shift + Vec3(0.3 - 0.12 * (i / 2), 0.4 + 0.2 * i, 0.0));
  }
}

// Copy k of the scene's actors and props, shifted along x, every name suffixed with k.
void add_copy(const scene::SceneModel& base, int k, scene::SceneModel& out) {
  const std::string suffix = std::to_string(k);
  const Vec3 shift(kCopySpacing * k, 0.0, 0.0);
  base.registry.each<scene::PropComponent>([&](scene::Entity e, const scene::PropComponent& p) {
    const scene::Entity c = out.registry.create();
    out.registry.add(c, scene::Named{base.name_of(e) + suffix});
    scene::PropComponent q = p;
    q.centre += shift;
    out.registry.add(c, q);
  });
  for (const scene::ActorScript& src : base.scripts) {
    scene::ActorScript s = src;
    scene::ActorComponent a = base.registry.get<scene::ActorComponent>(src.actor);
    a.start.origin += shift;
    a.script = int(out.scripts.size());
    s.actor = out.registry.create();
    out.registry.add(s.actor, scene::Named{base.name_of(src.actor) + suffix});
    out.registry.add(s.actor, a);
    s.script.actor.name += suffix;
    s.script.actor.start = a.start;
    for (script::ScriptAction& x : s.script.actions)
      for (motion::ParameterSetting& p : x.action.settings) {
        std::string& entity = p.value.target.entity;
        if (p.value.target.kind != motion::TargetRef::Kind::kPoint)
          entity.insert(std::min(entity.find('.'), entity.size()), suffix);
      }
    s.actions.clear();  // the bench's copies keep no waits
    s.actions.resize(s.script.actions.size());
    out.scripts.push_back(std::move(s));
  }
}

scene::SceneModel bench_scene_model(const std::string& path, bool stress, bool add_bodies) {
  scene::SceneModel base = scene::load_scene(path, {styles_dir(), {}});
  if (!stress && !add_bodies) return base;  // the scene itself, its triggers too
  scene::SceneModel out;
  out.source = base.source;
  out.fps = base.fps;
  out.duration = base.duration;
  const int copies = stress ? kStressCopies : 1;
  for (int k = 0; k < copies; ++k) add_copy(base, k, out);
  // The scene's own bodies, or the bench's.
  for (int k = 0; k < copies; ++k) {
    const std::string suffix = std::to_string(k);
    const Vec3 shift(kCopySpacing * k, 0.0, 0.0);
    base.registry.each<scene::RigidBodyComponent>(
        [&](scene::Entity e, const scene::RigidBodyComponent& b) {
          const scene::Entity c = out.registry.create();
          out.registry.add(c, scene::Named{base.name_of(e) + suffix});
          scene::RigidBodyComponent q = b;
          q.position += shift;
          out.registry.add(c, q);
        });
    if (add_bodies || stress) {
      const int have = int(base.registry.count<scene::RigidBodyComponent>());
      add_bench_bodies(out, "_" + suffix, shift, std::max(0, kBodiesPerCopy - have));
    }
  }
  return out;
}

}  // namespace

int bench_sandbox(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  bool stress = false;
  std::string path;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--stress")
      stress = true;
    else if (args[i] == "--scene")
      path = option_value(args, i);
    else
      throw Error("usage: shaker bench sandbox [--stress] [--scene FILE]");
  }
  bool add_bodies = false;
  if (path.empty()) {
    path = data_dir() + "/scenes/balls-at-a-box.toml";
    if (!std::filesystem::exists(path)) {
      path = data_dir() + "/scenes/reach.toml";
      add_bodies = true;
    }
  }
  const scene::SceneModel model = bench_scene_model(path, stress, add_bodies);
  motion::StyleLibrary styles(styles_dir(), humanoid());
  script::DirectorOptions options;
  options.fps = model.fps;
  scene::SceneState directed = scene::prepare_state(model);
  std::vector<scene::FailureRecord> failures;
  scene::direct_tolerant(model, styles, directed, options, failures);
  scene::predict_flights(model, styles, directed, options, failures);
  double best = HUGE_VAL;
  scene::SceneState state;
  for (int run = 0; run < 3; ++run) {
    state = directed;
    const double t0 = thread_cpu_seconds();
    scene::run_loop(model, styles, state, options, failures);
    best = std::min(best, thread_cpu_seconds() - t0);
  }
  const scene::SceneBodies& b = *state.bodies;
  const double simulated = b.frames / model.fps;
  out << "sandbox: frames=" << b.frames << " steps=" << b.steps
      << " bodies=" << b.trajectories.size() << " triggers=" << b.fired.size()
      << " resyntheses=" << b.resyntheses.size() << " ms=" << fixed(1000.0 * best, 1)
      << " actors=" << model.scripts.size() << " events=" << b.events.size()
      << " failures=" << b.failures.size() << " steps_per_s=" << fixed(b.steps / best, 0)
      << " realtime=" << fixed(simulated / best, 2) << "\n";
  return 0;
}

}  // namespace shaker::app
