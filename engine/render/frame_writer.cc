#include "render/frame_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/text_file.h"
#include "render/background_writer.h"
#include "render/contact_sheet.h"
#include "render/ground_truth_writer.h"
#include "render/output_guard.h"
#include "render/truth_picture.h"
#include "render/video.h"

namespace shaker::render {

namespace fs = std::filesystem;

std::string frame_file_name(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%06d.png", frame);
  return buf;
}

std::vector<int> select_frames(const FrameSequence& seq, int every, double from, double to) {
  if (every < 1) throw Error("--every must be at least 1, found " + std::to_string(every));
  if (!(from <= to))
    throw Error("the time range is empty (from " + std::to_string(from) + " s to " +
                std::to_string(to) + " s)");
  std::vector<int> out;
  for (int i = 0; i < seq.frame_count; i += every) {
    const double t = i / seq.fps;
    if (t >= from - 1e-9 && t <= to + 1e-9) out.push_back(i);
  }
  if (out.empty()) {
    throw Error("no frame lies in the time range " + std::to_string(from) + " s to " +
                std::to_string(to) + " s (the sequence lasts " +
                std::to_string((seq.frame_count - 1) / seq.fps) + " s)");
  }
  return out;
}

namespace {

void validate_cameras(const std::vector<Camera>& cameras) {
  if (cameras.empty()) throw Error("no camera to render with");
  std::set<std::string> names;
  for (const Camera& c : cameras) {
    if (c.name.empty() || c.name.find_first_of("/\\") != std::string::npos || c.name[0] == '.') {
      throw Error("camera name '" + c.name + "' cannot name a folder");
    }
    if (!names.insert(c.name).second) throw Error("two cameras are named '" + c.name + "'");
  }
}

// Removes the staging folders, and the output folders it made, unless the run completed.
struct Staging {
  std::vector<fs::path> paths;
  std::vector<std::string> made;
  bool done = false;
  ~Staging() {
    if (done) return;
    for (const fs::path& p : paths) {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
    remove_created_folders(made);
  }
};

// What one camera's pass needs: the run's choices and where its files go.
struct CameraPass {
  const FrameSequence& seq;
  const OutputOptions& o;
  const std::vector<int>& frames;
  const std::vector<int>& sheet_picks;
  const InterruptGuard& interrupts;
  GroundTruthWriter* truth;  // null without ground truth
  std::string ffmpeg;        // "" without video
  int total = 0;             // images of the whole run, for progress
  int* done = nullptr;
};

// Renders one camera's frames into `folder` (and `video` when ffmpeg runs): PNG encoding and
// the video pipe run on a worker thread while the next frame is drawn.
void render_camera(Renderer& renderer, const CameraPass& p, const Camera& camera,
                   const fs::path& folder, const fs::path& video_path) {
  const SequenceFraming framing(p.seq, camera);
  const int w = renderer.width(), h = renderer.height();
  ContactSheet sheet(w, h, p.o.contact_columns, p.o.contact_rows);
  ContactSheet truth_sheet(w, h, p.o.contact_columns, p.o.contact_rows);
  std::optional<VideoStream> video;
  if (!p.ffmpeg.empty()) video.emplace(p.ffmpeg, w, h, p.seq.fps / p.o.every, video_path);
  BackgroundWriter writer;  // after the video: joined before the video goes
  size_t next_pick = 0;
  if (p.truth) p.truth->begin_camera(camera.name, folder);
  for (size_t k = 0; k < p.frames.size(); ++k) {
    p.interrupts.check();
    const DrawList list = frame_at(p.seq, p.frames[k]);
    const CameraView view = resolve_camera(camera, framing.framing(list), double(w) / h);
    GroundTruth gt;
    Image image = p.truth ? renderer.render(list, view, gt) : renderer.render(list, view);
    std::vector<ActorKeypoints> keypoints;
    if (p.truth) keypoints = p.truth->add_frame(p.frames[k], list, view, gt);
    if (next_pick < p.sheet_picks.size() && p.sheet_picks[next_pick] == int(k)) {
      sheet.add(image, p.frames[k]);
      if (p.truth) truth_sheet.add(truth_picture(gt, keypoints), p.frames[k]);
      ++next_pick;
    }
    writer.submit([&video, path = (folder / frame_file_name(p.frames[k])).string(),
                   image = std::move(image)] {
      write_png(image, path);
      if (video) video->add(image);
    });
    if (p.o.progress) p.o.progress(++*p.done, p.total);
  }
  writer.finish();
  write_png(sheet.finish(), (folder / "contact.png").string());
  if (p.truth) {
    write_png(truth_sheet.finish(), (folder / "contact_truth.png").string());
    p.truth->end_camera();
  }
  if (video) video->finish();
}

// Moves a staged file or folder onto `target`, replacing what an earlier run left there.
void move_into_place(const fs::path& staged, const fs::path& target) {
  std::error_code ec;
  fs::remove_all(target, ec);
  fs::rename(staged, target, ec);
  if (ec) throw Error("cannot move '" + target.string() + "' into place: " + ec.message());
}

}  // namespace

OutputReport write_frames(Renderer& renderer, const FrameSequence& seq, const OutputOptions& o) {
  validate(seq);
  validate_cameras(o.cameras);
  if (o.contact_columns < 1 || o.contact_rows < 1) throw Error("bad contact sheet layout");
  const std::vector<int> frames = select_frames(seq, o.every, o.from_time, o.to_time);
  check_output_dir(o.dir);
  const fs::path dir(o.dir);
  Staging staging;
  staging.made = create_parent_folders((dir / "frames").string());
  remove_stale_staging(o.dir);
  const InterruptGuard interrupts;

  OutputReport report;
  report.frames = frames;
  const std::string ffmpeg = o.video ? find_ffmpeg() : "";
  if (!o.video) report.video_note = "video not asked for";
  if (o.video && ffmpeg.empty()) report.video_note = "ffmpeg is not on the PATH: no video written";
  // Segment ids come from the first frame; every later one is checked against them.
  std::optional<GroundTruthWriter> truth;
  if (o.ground_truth) truth.emplace(frame_at(seq, frames[0]));
  const std::vector<int> sheet_picks =
      evenly_spaced(int(frames.size()), o.contact_columns * o.contact_rows);
  int done = 0;
  const CameraPass pass{seq,        o,
                        frames,     sheet_picks,
                        interrupts, truth ? &*truth : nullptr,
                        ffmpeg,     int(frames.size() * o.cameras.size()),
                        &done};
  const std::string tag = kStagingPrefix + std::to_string(getpid()) + "-";
  std::vector<std::pair<fs::path, fs::path>> moves;  // staged -> final
  auto stage = [&](const std::string& name) {
    staging.paths.push_back(dir / (tag + name));
    moves.emplace_back(staging.paths.back(), dir / name);
    return staging.paths.back();
  };
  for (const Camera& c : o.cameras) {
    const fs::path folder = stage(c.name);
    fs::create_directories(folder);
    const fs::path video = ffmpeg.empty() ? fs::path() : stage(c.name + ".mp4");
    render_camera(renderer, pass, c, folder, video);
    report.folders.push_back((dir / c.name).string());
    if (!ffmpeg.empty()) report.videos.push_back((dir / (c.name + ".mp4")).string());
  }
  const char* run_files[] = {"cameras.json", "segments.json"};
  if (truth) {
    truth->write_cameras_json(stage(run_files[0]));
    truth->write_segments_json(stage(run_files[1]));
  }
  interrupts.check();
  // Everything exists: move it into place, replacing the outputs of an earlier run (a run
  // without ground truth removes an earlier run's, which would not match its frames).
  for (const auto& [staged, target] : moves) move_into_place(staged, target);
  if (!truth) {
    for (const char* f : run_files) {
      std::error_code ec;
      fs::remove(dir / f, ec);
    }
  }
  staging.done = true;
  return report;
}

}  // namespace shaker::render
