// `shaker bench preview` (issue 10): `preview --out` of the check-watch style at 1280x720 with
// one camera, against rendering the same frames without writing them, in the same run; then the
// same with the MP4. The stages (render and readback, PNG encoding) are timed apart on stderr so
// the breakdown is visible.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "app/bench_timing.h"
#include "app/cli_options.h"
#include "app/data_paths.h"
#include "app/preview_motions.h"
#include "core/error.h"
#include "render/frame_writer.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/video.h"

namespace shaker::app {

namespace {

namespace fs = std::filesystem;
// Milliseconds since `t0` (bench_timing.h's wall clock, seconds).
double ms_since(double t0) { return 1e3 * (wall_seconds() - t0); }

struct RenderOnly {
  double render_ms = 0.0;  // drawing and readback of every frame
  double png_ms = 0.0;     // encoding one frame, times the frame count
};

// Renders every frame as write_frames would, writing nothing; encodes the last one to time PNG.
RenderOnly render_only(render::Renderer& r, const render::FrameSequence& seq,
                       const render::Camera& camera, const std::string& png_path) {
  const render::SequenceFraming framing(seq, camera);
  const double aspect = double(r.width()) / r.height();
  RenderOnly out;
  render::Image last;
  const double t0 = wall_seconds();
  for (int i = 0; i < seq.frame_count; ++i) {
    const render::DrawList list = render::frame_at(seq, i);
    last = r.render(list, render::resolve_camera(camera, framing.framing(list), aspect));
  }
  out.render_ms = ms_since(t0);
  const double t1 = wall_seconds();
  for (int k = 0; k < 5; ++k) render::write_png(last, png_path);
  out.png_ms = ms_since(t1) / 5 * seq.frame_count;
  std::remove(png_path.c_str());
  return out;
}

double write_all(render::Renderer& r, const render::FrameSequence& seq,
                 const render::Camera& camera, const std::string& dir, bool video) {
  render::OutputOptions o;
  o.dir = dir;
  o.cameras = {camera};
  o.video = video;
  const double t0 = wall_seconds();
  render::write_frames(r, seq, o);
  const double ms = ms_since(t0);
  fs::remove_all(dir);
  return ms;
}

void print_line(std::ostream& out, const char* name, int frames, double a, double b) {
  char line[160];
  std::snprintf(line, sizeof line, "%s: frames=%d render_ms=%.1f total_ms=%.1f ratio=%.2f\n", name,
                frames, a, b, b / a);
  out << line;
}

}  // namespace

int bench_preview(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  std::string device = "lavapipe";
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--device") {
      device = option_value(args, i);
    } else {
      throw Error("unexpected argument " + describe_token(args[i]) +
                  " (shaker bench preview [--device NAME])");
    }
  }
  const std::string style = styles_dir() + "/check-watch/default.style";
  const render::FrameSequence seq = preview_sequence(load_preview_motions(style), 30.0);
  render::GpuOptions g;
  g.device = device;
  render::GpuContext gpu(g);
  render::Renderer r(gpu, render::RenderSettings{1280, 720});
  render::Camera camera;
  camera.name = "wide";
  camera.mode = render::CameraMode::kFrameAll;
  camera.margin = 1.3;
  const std::string tmp =
      (fs::temp_directory_path() / ("shaker-bench-preview-" + std::to_string(getpid()))).string();
  render_only(r, seq, camera, tmp + ".png");  // warm-up: pipelines, caches
  // Two alternating rounds, the best of each: the machine's load varies more than the stages.
  const bool video = !render::find_ffmpeg().empty();
  RenderOnly a{1e300, 1e300};
  double b = 1e300, c = 1e300;
  for (int round = 0; round < 2; ++round) {
    const RenderOnly ra = render_only(r, seq, camera, tmp + ".png");
    a = {std::min(a.render_ms, ra.render_ms), std::min(a.png_ms, ra.png_ms)};
    b = std::min(b, write_all(r, seq, camera, tmp, false));
    if (video) c = std::min(c, write_all(r, seq, camera, tmp, true));
  }
  err << "bench preview: device '" << gpu.device_name() << "', '" << style << "', "
      << seq.frame_count << " frames at 1280x720, best of 2 alternating rounds; render and "
      << "readback " << a.render_ms << " ms, PNG encoding alone " << a.png_ms << " ms\n";
  print_line(out, "preview", seq.frame_count, a.render_ms, b);
  if (!video) {
    err << "bench preview: ffmpeg is not on the PATH: no preview-video line\n";
    return 0;
  }
  print_line(out, "preview-video", seq.frame_count, a.render_ms, c);
  return 0;
}

}  // namespace shaker::app
