// H.264 video of the rendered frames by running ffmpeg (when it is on the PATH). The frames go
// to ffmpeg's standard input as raw RGBA while they are rendered, so the encoding overlaps the
// drawing instead of re-reading every PNG afterwards.
#pragma once

#include <sys/types.h>

#include <string>

#include "render/image.h"

namespace shaker::render {

// The ffmpeg executable found on PATH, or "" when there is none.
std::string find_ffmpeg();

// One MP4 being encoded: written to `out_path`.tmp and renamed by finish(). Deterministic:
// single-threaded, bit-exact flags. Odd sizes are padded to even for yuv420p.
class VideoStream {
 public:
  VideoStream(const std::string& ffmpeg, int width, int height, double fps,
              const std::string& out_path);
  // Unfinished: stops ffmpeg and removes the temporary file.
  ~VideoStream();
  VideoStream(const VideoStream&) = delete;
  VideoStream& operator=(const VideoStream&) = delete;

  // Sends one frame (of the stream's size). Throws shaker::Error when ffmpeg stopped reading.
  void add(const Image& frame);
  // Ends the input, waits for ffmpeg and renames the file into place; throws shaker::Error
  // with ffmpeg's exit status when it failed.
  void finish();

 private:
  void stop();

  int width_, height_;
  std::string out_path_, tmp_path_;
  pid_t pid_ = -1;
  int pipe_ = -1;
  int status_ = 0;  // ffmpeg's wait status once stopped
};

}  // namespace shaker::render
