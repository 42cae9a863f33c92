// The ground-truth outputs of a run (issue 18), beside the colour frames of frame_writer.h:
//   DIR/cameras.json                 per camera, intrinsics and per-frame extrinsics (pinhole.h)
//   DIR/segments.json                what each segment id is (segments.h)
//   DIR/<camera>/depth_NNNNNN.png    16-bit depth along the optical axis, mm, 0 nothing hit
//   DIR/<camera>/segment_NNNNNN.png  16-bit segment ids
//   DIR/<camera>/keypoints.jsonl     one line per frame and actor (keypoints.h)
//   DIR/<camera>/coco.json           the camera's frames in COCO's keypoint format (coco.h)
//   DIR/<camera>/contact_truth.png   the contact sheet's frames in false colour (truth_picture.h)
// The writer puts the per-camera files into the camera's staging folder and the two run files
// where it is told; the frame writer renames everything into place once the run has finished.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>

#include "render/coco.h"
#include "render/draw_list.h"
#include "render/ground_truth.h"
#include "render/keypoints.h"
#include "render/segments.h"

namespace shaker::render {

std::string depth_file_name(int frame);    // "depth_000123.png"
std::string segment_file_name(int frame);  // "segment_000123.png"

class GroundTruthWriter {
 public:
  // The segment ids of the run, from its first frame.
  explicit GroundTruthWriter(const DrawList& first_frame);

  void begin_camera(const std::string& name, const std::filesystem::path& folder);
  // Writes the frame's depth and segment images into the camera's folder and keeps its camera
  // parameters, keypoints and COCO entries. Throws when the frame's entities differ from the
  // first frame's. Returns the actors' keypoints.
  std::vector<ActorKeypoints> add_frame(int frame, const DrawList& list, const CameraView& view,
                                        const GroundTruth& truth);
  // Writes the camera's keypoints.jsonl and coco.json.
  void end_camera();
  void write_cameras_json(const std::filesystem::path& path) const;
  void write_segments_json(const std::filesystem::path& path) const;

  const SegmentTable& segments() const { return segments_; }

 private:
  SegmentTable segments_;
  std::filesystem::path folder_;
  std::string cameras_;  // the finished cameras' entries of cameras.json
  std::string camera_head_, camera_frames_;
  std::ostringstream keypoints_;
  CocoWriter coco_;
};

// Writes `text` to `path` via a temporary file and a rename; throws shaker::Error naming it.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace shaker::render
