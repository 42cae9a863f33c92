// The frame outputs (issue 4, the layout the scenes issue reuses): for every camera,
// DIR/<camera>/frame_000123.png for every selected frame, DIR/<camera>/contact.png (a grid of
// evenly spaced frames labelled with their numbers) and, when ffmpeg is on the PATH,
// DIR/<camera>.mp4 (H.264). Everything is written into a hidden staging folder and renamed into
// place at the end, so a failed run leaves no partial images or videos behind. With
// ground_truth, the files of ground_truth_writer.h are written and staged the same way.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/frame_sequence.h"
#include "render/renderer.h"

namespace shaker::render {

struct OutputOptions {
  std::string dir;
  std::vector<Camera> cameras;  // at least one; names must be unique file names
  int every = 1;                // every Nth frame
  double from_time = 0.0;       // seconds; frames with from_time <= t <= to_time
  double to_time = 1e300;
  bool video = true;          // when ffmpeg is found
  bool ground_truth = false;  // cameras.json, segments.json, depth, segments, keypoints, COCO
  int contact_columns = 4;    // contact sheet layout: up to columns x rows frames
  int contact_rows = 3;
  // Called after each rendered image with (done, total); the app draws a progress bar.
  std::function<void(int done, int total)> progress;
};

struct OutputReport {
  std::vector<int> frames;           // the frame numbers written
  std::vector<std::string> folders;  // DIR/<camera>, per camera
  std::vector<std::string> videos;   // DIR/<camera>.mp4 written
  std::string video_note;            // why there is no video, when there is none
};

// Validates the options (cameras, names, every >= 1, a non-empty time range that selects at
// least one frame), checks the directory (output_guard.h), then renders and writes everything:
// the directory is made when missing (and removed again when the run fails), stale staging of
// dead processes in it removed, and SIGINT or SIGTERM stop the run at the next frame leaving
// nothing of it.
OutputReport write_frames(Renderer& renderer, const FrameSequence& seq, const OutputOptions& o);

// The selected frame indices, in order.
std::vector<int> select_frames(const FrameSequence& seq, int every, double from, double to);

// The frame name, "frame_000123.png".
std::string frame_file_name(int frame);

}  // namespace shaker::render
