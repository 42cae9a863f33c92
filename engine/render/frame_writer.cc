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
  const std::string ffmpeg = o.video ? find_ffmpeg() : "";

  OutputReport report;
  report.frames = frames;
  if (!o.video) report.video_note = "video not asked for";
  if (o.video && ffmpeg.empty()) report.video_note = "ffmpeg is not on the PATH: no video written";
  const std::string tag = kStagingPrefix + std::to_string(getpid()) + "-";
  for (const Camera& c : o.cameras) {
    staging.paths.push_back(dir / (tag + c.name));
    fs::create_directories(staging.paths.back());
  }
  // Segment ids come from the first frame; every later one is checked against them.
  std::optional<GroundTruthWriter> truth;
  if (o.ground_truth) truth.emplace(frame_at(seq, frames[0]));
  const std::vector<int> sheet_picks =
      evenly_spaced(int(frames.size()), o.contact_columns * o.contact_rows);
  const int total = int(frames.size() * o.cameras.size());
  int done = 0;
  for (size_t ci = 0; ci < o.cameras.size(); ++ci) {
    const Camera& camera = o.cameras[ci];
    const SequenceFraming framing(seq, camera);
    ContactSheet sheet(renderer.width(), renderer.height(), o.contact_columns, o.contact_rows);
    ContactSheet truth_sheet(renderer.width(), renderer.height(), o.contact_columns,
                             o.contact_rows);
    size_t next_pick = 0;
    if (truth) truth->begin_camera(camera.name, staging.paths[ci]);
    for (size_t k = 0; k < frames.size(); ++k) {
      interrupts.check();
      const DrawList list = frame_at(seq, frames[k]);
      const CameraView view = resolve_camera(camera, framing.framing(list),
                                             double(renderer.width()) / renderer.height());
      GroundTruth gt;
      const Image image = truth ? renderer.render(list, view, gt) : renderer.render(list, view);
      std::vector<ActorKeypoints> keypoints;
      if (truth) keypoints = truth->add_frame(frames[k], list, view, gt);
      write_png(image, (staging.paths[ci] / frame_file_name(frames[k])).string());
      if (next_pick < sheet_picks.size() && sheet_picks[next_pick] == int(k)) {
        sheet.add(image, frames[k]);
        if (truth) truth_sheet.add(truth_picture(gt, keypoints), frames[k]);
        ++next_pick;
      }
      if (o.progress) o.progress(++done, total);
    }
    write_png(sheet.finish(), (staging.paths[ci] / "contact.png").string());
    if (truth) {
      write_png(truth_sheet.finish(), (staging.paths[ci] / "contact_truth.png").string());
      truth->end_camera();
    }
    if (!ffmpeg.empty()) {
      const fs::path video = dir / (tag + camera.name + ".mp4");
      staging.paths.push_back(video);
      encode_video(ffmpeg, staging.paths[ci].string(), seq.fps / o.every, video.string());
    }
  }
  const char* run_files[] = {"cameras.json", "segments.json"};
  if (truth) {
    for (const char* f : run_files) staging.paths.push_back(dir / (tag + f));
    truth->write_cameras_json(dir / (tag + run_files[0]));
    truth->write_segments_json(dir / (tag + run_files[1]));
  }
  interrupts.check();
  // Everything exists: move it into place, replacing the outputs of an earlier run (a run
  // without ground truth removes an earlier run's, which would not match its frames).
  for (size_t ci = 0; ci < o.cameras.size(); ++ci) {
    const fs::path folder = dir / o.cameras[ci].name;
    std::error_code ec;
    fs::remove_all(folder, ec);
    fs::rename(staging.paths[ci], folder, ec);
    if (ec) throw Error("cannot move frames into '" + folder.string() + "': " + ec.message());
    report.folders.push_back(folder.string());
    if (!ffmpeg.empty()) {
      const fs::path video = dir / (o.cameras[ci].name + ".mp4");
      fs::rename(dir / (tag + o.cameras[ci].name + ".mp4"), video, ec);
      if (ec) throw Error("cannot move the video to '" + video.string() + "': " + ec.message());
      report.videos.push_back(video.string());
    }
  }
  for (const char* f : run_files) {
    std::error_code ec;
    if (!truth) {
      fs::remove(dir / f, ec);
      continue;
    }
    fs::rename(dir / (tag + f), dir / f, ec);
    if (ec) throw Error("cannot move '" + (dir / f).string() + "' into place: " + ec.message());
  }
  staging.done = true;
  return report;
}

}  // namespace shaker::render
