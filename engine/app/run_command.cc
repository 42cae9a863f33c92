// `shaker run [SCENE] [--out DIR] [--no-render] [--set ACTOR.ACTION.PARAM=VALUE]... [--every N]
// [--size WxH] [--export-handles]`: a scene file (docs/scene-format.md) through the scene's
// stages — every actor directed in coordination order — into BVH files, metrics.json and the
// frames of every camera; with no SCENE the shipped default scene into out/ (the README's main
// job). Prints the figures as a short table.

#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "app/bench_timing.h"
#include "app/cli_options.h"
#include "app/data_paths.h"
#include "app/scene_frames.h"
#include "core/error.h"
#include "io/bvh_writer.h"
#include "io/gltf_writer.h"
#include "io/output_files.h"
#include "quality/metrics.h"
#include "render/frame_writer.h"
#include "render/output_guard.h"
#include "scene/loop_events.h"
#include "scene/run_scene.h"
#include "scene/scene_file.h"
#include "scene/scene_metrics.h"
#include "scene/scene_world.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

struct RunOptions {
  std::string scene, out_dir;
  bool render = true, handles = false, gltf = false, ground_truth = false;
  std::vector<std::string> overrides;
  int every = 1, width = 1280, height = 720;
};

const char kUsage[] =
    "usage: shaker run [SCENE] [--out DIR] [--no-render] [--set ACTOR.ACTION.PARAM=VALUE]... "
    "[--every N] [--size WxH] [--export-handles] [--gltf] [--ground-truth]";

RunOptions parse(std::span<const std::string> args) {
  RunOptions o;
  const std::vector<std::string> known = {"--out",  "--no-render",      "--set",  "--every",
                                          "--size", "--export-handles", "--gltf", "--ground-truth"};
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out") {
      o.out_dir = option_value(args, i);
    } else if (a == "--no-render") {
      o.render = false;
    } else if (a == "--export-handles") {
      o.handles = true;
    } else if (a == "--gltf") {
      o.gltf = true;
    } else if (a == "--ground-truth") {
      o.ground_truth = true;
    } else if (a == "--set") {
      o.overrides.push_back(option_value(args, i));
    } else if (a == "--every") {
      const double n = whole_number(option_value(args, i));
      if (!(n >= 1 && n <= 10000)) throw Error("--every: expected a whole number 1..10000");
      o.every = int(n);
    } else if (a == "--size") {
      const ImageSize size = parse_image_size(option_value(args, i));
      o.width = size.width;
      o.height = size.height;
    } else if (a.starts_with("-")) {
      throw Error("unknown option " + describe_token(a) + did_you_mean(a, known) + "\n" + kUsage);
    } else if (o.scene.empty()) {
      o.scene = a;
    } else {
      throw Error(std::string("one scene at a time\n") + kUsage);
    }
  }
  if (o.scene.empty()) {
    o.scene = (std::filesystem::path(data_dir()) / "scenes" / "default.toml").string();
    if (o.out_dir.empty()) o.out_dir = "out";
  }
  if ((o.gltf || o.handles || o.ground_truth) && o.out_dir.empty())
    throw Error("--gltf, --export-handles and --ground-truth write files: they need --out DIR");
  if (o.ground_truth && !o.render)
    throw Error("--ground-truth comes with the rendered frames: it cannot go with --no-render");
  return o;
}

// glTF's shapes are the skeleton's: a cylinder goes as the capsule of its size, a convex hull as
// the box of its points.
Shape solid_shape(scene::Shape kind, const Vec3& size) {
  Shape s;
  switch (kind) {
    case scene::Shape::kBox:
    case scene::Shape::kConvexHull:
      s.kind = ShapeKind::kBox;
      s.extent = size;
      break;
    case scene::Shape::kSphere:
      s.kind = ShapeKind::kEllipsoid;
      s.extent = Vec3(size.x);
      break;
    case scene::Shape::kCapsule:
    case scene::Shape::kCylinder:
      s.kind = ShapeKind::kCapsule;
      s.extent = Vec3(size.x, size.y, size.x);
      break;
  }
  return s;
}

// A rigid body's pose at every frame the world simulated (one pose: it was not simulated).
std::vector<Transform> body_poses(const scene::SceneModel& scene, const scene::SceneState& state,
                                  scene::Entity e) {
  const scene::RigidBodyComponent& b = scene.registry.get<scene::RigidBodyComponent>(e);
  if (state.bodies)
    for (const physics::BodyTrajectory& tr : state.bodies->trajectories)
      if (tr.name == scene.name_of(e)) {
        std::vector<Transform> out;
        for (const physics::BodyState& f : tr.frames) out.push_back({f.position, f.rotation});
        return out;
      }
  return {Transform{b.position, b.rotation}};
}

// The whole animated scene for glTF: every actor's final-cut, the props, and the bodies as the
// world flew them.
GltfScene gltf_scene(const scene::SceneModel& scene, const scene::SceneState& state) {
  GltfScene g;
  for (size_t s = 0; s < state.actors.size(); ++s) {
    const scene::ActorComponent& a =
        scene.registry.get<scene::ActorComponent>(scene.scripts[s].actor);
    g.characters.push_back({state.actors[s].script.actor.name, a.character, a.colour,
                            state.actors[s].director.final_cut->clip->frames()});
  }
  scene.registry.each<scene::PropComponent>([&](scene::Entity e, const scene::PropComponent& p) {
    g.solids.push_back({scene.name_of(e),
                        solid_shape(p.shape, p.size),
                        p.colour,
                        scene.fps,
                        0.0,
                        {Transform{p.centre, axis_angle({0, 1, 0}, p.facing)}}});
  });
  scene.registry.each<scene::RigidBodyComponent>(
      [&](scene::Entity e, const scene::RigidBodyComponent& b) {
        g.solids.push_back({scene.name_of(e), solid_shape(b.shape, b.size), b.colour, scene.fps,
                            0.0, body_poses(scene, state, e)});
      });
  return g;
}

// DIR/<actor>.handles.csv: time, then x,y,z of every standard handle, per frame.
std::string handles_csv(const scene::SceneModel& scene, const scene::SceneState& state, int s) {
  const CharacterModel& m = *scene.scripts[size_t(s)].script.actor.character;
  const SampledPrimitive& cut = *state.actors[size_t(s)].director.final_cut->clip;
  std::string out = "time";
  for (const Handle& h : m.handles()) out += "," + h.name + ".x," + h.name + ".y," + h.name + ".z";
  out += "\n";
  Pose p = m.rest_pose();
  char b[64];
  for (int f = 0; f < cut.frames().frame_count; ++f) {
    const double t = cut.frames().start + f / cut.frames().fps;
    cut.pose(t, p);
    std::snprintf(b, sizeof b, "%.4f", t);
    out += b;
    for (const Handle& h : m.handles()) {
      const Vec3 w = world_point(m, p, h.bodypart, h.point);
      std::snprintf(b, sizeof b, ",%.6f,%.6f,%.6f", w.x, w.y, w.z);
      out += b;
    }
    out += "\n";
  }
  return out;
}

void render_scene(const RunOptions& o, const scene::SceneModel& scene,
                  const scene::SceneState& state, std::ostream& err) {
  const render::FrameSequence seq = scene_sequence(scene, state);
  render::GpuContext gpu(render::GpuOptions{});
  render::Renderer renderer(gpu, scene_render_settings(scene, o.width, o.height));
  render::OutputOptions w;
  w.dir = o.out_dir;
  w.cameras = scene_cameras(scene);
  w.every = o.every;
  w.ground_truth = o.ground_truth;
  w.progress = render_progress(err);
  render::write_frames(renderer, seq, w);
}

std::string opt2(const std::optional<double>& v) { return v ? fixed(*v, 2) : "none"; }

void print_figures(const scene::SceneFigures& f, int passes, std::ostream& out) {
  out << "run: scene=" << f.scene << " actors=" << f.actors.size() << " passes=" << passes << "\n";
  for (const scene::ActorFigures& a : f.actors) {
    out << "actor: name=" << a.name << " frames=" << a.metrics.frames << " "
        << quality::format_metrics(a.metrics) << " pop_at=" << a.metrics.pop.handle << "@"
        << fixed(a.metrics.pop.frame / f.fps, 3) << "\n";
    for (const scene::ActionFigures& x : a.actions) {
      out << "  action: id=" << x.id << " model=" << x.model << " style=" << x.style
          << " from_s=" << fixed(x.start_s, 3) << " to_s=" << fixed(x.end_s, 3)
          << " goal_error_mm=" << opt2(x.goal_error_mm)
          << " goal_error_deg=" << opt2(x.goal_error_deg) << "\n";
    }
  }
  for (const scene::PairFigures& p : f.pairs) {
    out << "pair: " << p.a << " " << p.b
        << " min_distance_mm=" << fixed(p.measures.min_distance_mm, 2)
        << " interpenetration_mm=" << fixed(p.measures.interpenetration_mm, 2)
        << " interpenetration_frames=" << p.measures.interpenetration_frames << "\n";
  }
}

}  // namespace

int run_run(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  const RunOptions o = parse(args);
  // Loaded before the output folder is touched: a bad scene leaves nothing behind.
  scene::SceneModel loaded = scene::load_scene(o.scene, {styles_dir(), o.overrides});
  if (!o.out_dir.empty()) render::check_output_dir(o.out_dir);
  const DirectedScene directed = direct_scene(std::move(loaded));
  const scene::SceneModel& model = directed.model;
  const scene::SceneState& state = directed.state;
  const scene::SceneFigures figures = scene::measure_scene(model, state, o.overrides);
  for (const scene::ActorRun& a : state.actors)
    for (const script::PerformedAction& p : a.director.performance.actions)
      for (const std::string& r : p.output.reports)
        err << "note: " << a.script.actor.name << ": " << p.entry->name << ": " << r << "\n";
  if (!o.out_dir.empty()) {
    if (o.render) render_scene(o, model, state, err);
    std::vector<OutputFile> files;
    for (size_t s = 0; s < state.actors.size(); ++s) {
      const std::string base = o.out_dir + "/" + state.actors[s].script.actor.name;
      const SampledPrimitive& cut = *state.actors[s].director.final_cut->clip;
      files.push_back({base + ".bvh", format_bvh(cut, cut.frames().fps)});
      if (o.handles) files.push_back({base + ".handles.csv", handles_csv(model, state, int(s))});
    }
    files.push_back({o.out_dir + "/metrics.json", scene::scene_metrics_json(figures)});
    files.push_back({o.out_dir + "/events.jsonl",
                     state.bodies ? scene::events_jsonl(model, *state.bodies) : std::string()});
    if (o.gltf) {
      for (OutputFile& f : gltf_output_files(gltf_scene(model, state), o.out_dir + "/scene.gltf"))
        files.push_back(std::move(f));
    }
    write_output_files(files);
  }
  print_figures(figures, state.passes, out);
  return 0;
}

}  // namespace shaker::app
