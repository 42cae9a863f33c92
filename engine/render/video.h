// H.264 video from a folder of PNG frames by running ffmpeg (when it is on the PATH).
#pragma once

#include <string>

namespace shaker::render {

// The ffmpeg executable found on PATH, or "" when there is none.
std::string find_ffmpeg();

// Encodes `frames_dir`/frame_*.png (in name order) at `fps` into `out_path` (written to a
// temporary file and renamed). Deterministic: single-threaded, bit-exact flags. Throws
// shaker::Error with ffmpeg's exit status when it fails.
void encode_video(const std::string& ffmpeg, const std::string& frames_dir, double fps,
                  const std::string& out_path);

}  // namespace shaker::render
