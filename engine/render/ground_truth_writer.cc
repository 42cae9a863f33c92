#include "render/ground_truth_writer.h"

#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/json_text.h"
#include "render/frame_writer.h"
#include "render/image.h"
#include "render/keypoints.h"
#include "render/pinhole.h"

namespace shaker::render {

namespace fs = std::filesystem;

namespace {

std::string numbered(const char* stem, int frame) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%s_%06d.png", stem, frame);
  return buf;
}

std::string camera_intrinsics(const std::string& name, const Pinhole& c) {
  return "{\"name\": " + json_string(name) + ", \"width\": " + std::to_string(c.width) +
         ", \"height\": " + std::to_string(c.height) + ", \"fx\": " + json_number(c.fx) +
         ", \"fy\": " + json_number(c.fy) + ", \"cx\": " + json_number(c.cx) +
         ", \"cy\": " + json_number(c.cy) + ", \"near\": " + json_number(c.near) +
         ", \"far\": " + json_number(c.far) + ", \"frames\": [";
}

std::string camera_frame(int frame, const Pinhole& c) {
  std::string rows;
  for (int r = 0; r < 3; ++r) {
    rows += std::string(r ? ", " : "") + json_vec3(Vec3(c.R[0][r], c.R[1][r], c.R[2][r]));
  }
  return "\n    {\"frame\": " + std::to_string(frame) + ", \"R\": [" + rows +
         "], \"t\": " + json_vec3(c.t) + "}";
}

}  // namespace

std::string depth_file_name(int frame) { return numbered("depth", frame); }
std::string segment_file_name(int frame) { return numbered("segment", frame); }

void write_text_file(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error("cannot write '" + tmp.string() + "'");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec)
    throw Error("cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + ec.message());
}

GroundTruthWriter::GroundTruthWriter(const DrawList& first_frame)
    : segments_(segment_table(first_frame)) {}

void GroundTruthWriter::begin_camera(const std::string& name, const fs::path& folder) {
  folder_ = folder;
  camera_head_ = name;  // the intrinsics follow with the first frame
  camera_frames_.clear();
  keypoints_.str("");
  coco_ = CocoWriter();
}

std::vector<ActorKeypoints> GroundTruthWriter::add_frame(int frame, const DrawList& list,
                                                         const CameraView& view,
                                                         const GroundTruth& truth) {
  check_segments(segments_, list, frame);
  write_png16(truth.depth_mm, truth.width, truth.height,
              (folder_ / depth_file_name(frame)).string());
  write_png16(truth.segment, truth.width, truth.height,
              (folder_ / segment_file_name(frame)).string());
  const Pinhole cam = pinhole(view, truth.width, truth.height);
  if (camera_frames_.empty()) camera_head_ = camera_intrinsics(camera_head_, cam);
  camera_frames_ += (camera_frames_.empty() ? "" : ",") + camera_frame(frame, cam);
  coco_.add_image(frame, frame_file_name(frame), truth.width, truth.height);
  std::vector<ActorKeypoints> actors;
  for (int a = 0; a < int(list.actors.size()); ++a) {
    const Figure& f = list.actors[a];
    actors.push_back(actor_keypoints(f, figure_entity(f, "actor", a), cam, truth));
    keypoints_ << keypoints_json_line(frame, actors.back()) << "\n";
    coco_.add_actor(actors.back(), truth, segments_.first_actor_id[a], f.model->bodypart_count());
  }
  return actors;
}

void GroundTruthWriter::end_camera() {
  write_text_file(folder_ / "keypoints.jsonl", keypoints_.str());
  write_text_file(folder_ / "coco.json", coco_.json());
  cameras_ += (cameras_.empty() ? "\n  " : ",\n  ") + camera_head_ + camera_frames_ + "]}";
}

void GroundTruthWriter::write_cameras_json(const fs::path& path) const {
  write_text_file(path, "{\"cameras\": [" + cameras_ + "\n]}\n");
}

void GroundTruthWriter::write_segments_json(const fs::path& path) const {
  write_text_file(path, segments_json(segments_));
}

}  // namespace shaker::render
