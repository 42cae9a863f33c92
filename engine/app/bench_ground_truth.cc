// `shaker bench ground-truth` (issue 18): the scene of `shaker bench render` at 1280x720 on
// lavapipe, the colour frame alone and the colour frame with its ground truth (the ground-truth
// pass, its readback and every actor's keypoints), each the median of N frames after warm-up,
// alternating so both see the same load. PNG encoding, which the frame writer adds to both, is
// timed apart.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "app/bench_render_set.h"
#include "app/bench_timing.h"
#include "core/error.h"
#include "render/image.h"
#include "render/keypoints.h"
#include "render/pinhole.h"
#include "render/renderer.h"

namespace shaker::app {

namespace {

using namespace shaker::render;

// Milliseconds since `t0` (bench_timing.h's wall clock, seconds).
double ms_since(double t0) { return 1e3 * (wall_seconds() - t0); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int bench_ground_truth(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  std::string device = "lavapipe";
  int frames = 30;
  const int width = 1280, height = 720;
  for (size_t i = 0; i < args.size(); ++i) {
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw Error("option " + args[i] + " needs a value");
      return args[++i];
    };
    if (args[i] == "--device") {
      device = value();
    } else if (args[i] == "--frames") {
      frames = std::stoi(value());
    } else {
      throw Error("unexpected argument " + describe_token(args[i]) +
                  "' (shaker bench ground-truth [--device NAME] [--frames N])");
    }
  }
  if (frames < 30) throw Error("--frames must be at least 30, found " + std::to_string(frames));
  GpuOptions o;
  o.device = device;
  GpuContext gpu(o);
  Renderer r(gpu, RenderSettings{width, height});
  const DrawList list = benchmark_set();
  Camera camera;
  const CameraView view =
      resolve_camera(camera, camera_framing(camera, list), double(width) / height);
  const Pinhole cam = pinhole(view, width, height);
  GroundTruth truth;
  auto with_truth = [&] {
    const Image image = r.render(list, view, truth);
    for (const Figure& f : list.actors) actor_keypoints(f, f.name, cam, truth);
    return image;
  };
  for (int i = 0; i < 5; ++i) r.render(list, view), with_truth();  // warm-up
  std::vector<double> colour_ms, all_ms;
  for (int i = 0; i < frames; ++i) {
    double t0 = wall_seconds();
    r.render(list, view);
    colour_ms.push_back(ms_since(t0));
    t0 = wall_seconds();
    with_truth();
    all_ms.push_back(ms_since(t0));
  }
  // PNG encoding of one frame's files, the colour frame's and the two 16-bit images'.
  const Image image = with_truth();
  const std::string tmp = (std::filesystem::temp_directory_path() / "shaker-bench-gt-").string();
  double t0 = wall_seconds();
  write_png(image, tmp + "colour.png");
  const double colour_png = ms_since(t0);
  t0 = wall_seconds();
  write_png16(truth.depth_mm, width, height, tmp + "depth.png");
  write_png16(truth.segment, width, height, tmp + "segment.png");
  const double truth_png = ms_since(t0);
  for (const char* f : {"colour.png", "depth.png", "segment.png"}) std::remove((tmp + f).c_str());
  err << "bench ground-truth: device '" << gpu.device_name() << "', " << frames
      << " frames each, alternating; PNG encoding of one frame: colour " << colour_png
      << " ms, depth and segment " << truth_png << " ms\n";
  char line[160];
  const double a = median(colour_ms), b = median(all_ms);
  std::snprintf(line, sizeof line,
                "ground-truth: width=%d height=%d colour_ms=%.2f all_ms=%.2f ratio=%.2f\n", width,
                height, a, b, b / a);
  out << line;
  return 0;
}

}  // namespace shaker::app
