// `shaker frame SCENE --time T [--camera NAME] [--size WxH] [--set ...] --out FILE.png` and
// `shaker view SCENE [--set ...]`: one frame of a run scene as a PNG, framed as `shaker run`
// frames it; or the scene in the GLFW viewer (render/viewer.h's keys).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "app/cli_options.h"
#include "app/scene_frames.h"
#include "core/error.h"
#include "render/frame_writer.h"
#include "render/ground_truth_writer.h"
#include "render/image.h"
#include "render/output_guard.h"
#include "render/renderer.h"
#include "render/viewer.h"

namespace shaker::app {

namespace {

struct FrameOptions {
  std::string scene, camera, out;
  double time = NAN;
  int width = 1280, height = 720;
  bool ground_truth = false;
  std::vector<std::string> overrides;
};

const char kFrameUsage[] =
    "usage: shaker frame SCENE --time T [--camera NAME] [--size WxH] [--set A.ACTION.P=V]... "
    "[--ground-truth] --out FILE.png";

FrameOptions parse_frame(std::span<const std::string> args) {
  FrameOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--time") {
      o.time = parse_seconds(a, option_value(args, i));
    } else if (a == "--camera") {
      o.camera = option_value(args, i);
    } else if (a == "--out") {
      o.out = option_value(args, i);
    } else if (a == "--set") {
      o.overrides.push_back(option_value(args, i));
    } else if (a == "--ground-truth") {
      o.ground_truth = true;
    } else if (a == "--size") {
      const ImageSize size = parse_image_size(option_value(args, i));
      o.width = size.width;
      o.height = size.height;
    } else if (a.starts_with("-")) {
      throw Error(
          "unknown option " + describe_token(a) +
          did_you_mean(a, {"--time", "--camera", "--out", "--set", "--size", "--ground-truth"}) +
          "\n" + kFrameUsage);
    } else if (o.scene.empty()) {
      o.scene = a;
    } else {
      throw Error(std::string("one scene at a time\n") + kFrameUsage);
    }
  }
  if (o.scene.empty() || std::isnan(o.time) || o.out.empty()) throw Error(kFrameUsage);
  if (!o.out.ends_with(".png")) throw Error("--out must end in .png, got " + describe_token(o.out));
  return o;
}

render::Camera pick_camera(const std::vector<render::Camera>& cameras, const std::string& name) {
  if (name.empty()) return cameras.front();
  std::vector<std::string> names;
  for (const render::Camera& c : cameras) {
    if (c.name == name) return c;
    names.push_back(c.name);
  }
  throw Error("the scene has no camera " + describe_token(name) + did_you_mean(name, names));
}

// --ground-truth: the frame writer's files for this one frame, renamed after FILE.png —
// FILE.depth.png, FILE.segment.png, FILE.keypoints.jsonl, FILE.coco.json, FILE.cameras.json
// and FILE.segments.json (FILE without .png). Staged in a hidden folder beside it and moved
// into place only when all of it was written.
void write_frame_with_truth(render::Renderer& renderer, const render::FrameSequence& seq,
                            const render::Camera& camera, int frame, const std::string& png) {
  namespace fs = std::filesystem;
  const fs::path out(png), stem = out.parent_path() / out.stem();
  const fs::path staging = out.parent_path() / (std::string(render::kStagingPrefix) +
                                                std::to_string(getpid()) + "-frame");
  render::OutputOptions w;
  w.dir = staging.string();
  w.cameras = {camera};
  w.from_time = w.to_time = frame / seq.fps;
  w.video = false;
  w.ground_truth = true;
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{staging};
  render::write_frames(renderer, seq, w);
  const fs::path cam = staging / camera.name;
  const std::pair<fs::path, std::string> moves[] = {
      {cam / render::frame_file_name(frame), ".png"},
      {cam / render::depth_file_name(frame), ".depth.png"},
      {cam / render::segment_file_name(frame), ".segment.png"},
      {cam / "keypoints.jsonl", ".keypoints.jsonl"},
      {cam / "coco.json", ".coco.json"},
      {staging / "cameras.json", ".cameras.json"},
      {staging / "segments.json", ".segments.json"}};
  for (const auto& [from, suffix] : moves) {
    std::error_code ec;
    fs::rename(from, stem.string() + suffix, ec);
    if (ec) throw Error("cannot move '" + stem.string() + suffix + "' into place: " + ec.message());
  }
}

}  // namespace

int run_frame(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  const FrameOptions o = parse_frame(args);
  const DirectedScene d = direct_scene_file(o.scene, o.overrides);
  const render::Camera camera = pick_camera(scene_cameras(d.model), o.camera);
  const render::FrameSequence seq = scene_sequence(d.model, d.state);
  const double last = (seq.frame_count - 1) / seq.fps;
  if (o.time > last + 1e-9)
    throw Error("--time: expected 0.." + format_number(last) + " s (the scene's end), got " +
                format_number(o.time));
  const int frame = std::min(int(std::lround(o.time * seq.fps)), seq.frame_count - 1);
  render::GpuContext gpu(render::GpuOptions{});
  render::Renderer renderer(gpu, scene_render_settings(d.model, o.width, o.height));
  if (o.ground_truth) {
    write_frame_with_truth(renderer, seq, camera, frame, o.out);
  } else {
    const render::SequenceFraming framing(seq, camera);
    const render::DrawList list = render::frame_at(seq, frame);
    const render::CameraView view =
        render::resolve_camera(camera, framing.framing(list), double(o.width) / o.height);
    const std::string tmp = o.out + ".tmp.png";
    render::write_png(renderer.render(list, view), tmp);
    std::filesystem::rename(tmp, o.out);
  }
  out << "frame: scene=" << o.scene << " camera=" << camera.name << " frame=" << frame
      << " time=" << format_number(frame / seq.fps) << " out=" << o.out << "\n";
  return 0;
}

int run_view(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  std::string scene;
  std::vector<std::string> overrides;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--set") {
      overrides.push_back(option_value(args, i));
    } else if (args[i].starts_with("-") || !scene.empty()) {
      throw Error("usage: shaker view SCENE [--set A.ACTION.P=V]...");
    } else {
      scene = args[i];
    }
  }
  if (scene.empty()) throw Error("usage: shaker view SCENE [--set A.ACTION.P=V]...");
  render::require_display();
  const DirectedScene d = direct_scene_file(scene, overrides);
  render::ViewerOptions v;
  v.title = "shaker view " + scene;
  const render::RenderSettings lit = scene_render_settings(d.model, v.width, v.height);
  v.light = lit.light;
  v.light_intensity = lit.light_intensity;
  out << "viewer: " << render::kViewerKeys << std::endl;
  render::run_viewer(scene_sequence(d.model, d.state), scene_cameras(d.model), v);
  return 0;
}

}  // namespace shaker::app
