#include "render/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

extern char** environ;

namespace shaker::render {

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string p(path);
  size_t start = 0;
  while (start <= p.size()) {
    const size_t end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty()) {
      const std::string candidate = dir + "/ffmpeg";
      if (access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

namespace {

std::vector<std::string> ffmpeg_arguments(const std::string& ffmpeg, int width, int height,
                                          double fps, const std::string& out) {
  char rate[32], size[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  return {ffmpeg,
          "-nostdin",
          "-y",
          "-loglevel",
          "error",
          "-f",
          "rawvideo",
          "-pix_fmt",
          "rgba",
          "-s",
          size,
          "-framerate",
          rate,
          "-i",
          "pipe:0",
          "-vf",
          "pad=ceil(iw/2)*2:ceil(ih/2)*2",
          "-c:v",
          "libx264",
          "-preset",
          "veryfast",
          "-pix_fmt",
          "yuv420p",
          "-threads",
          "1",
          "-fflags",
          "+bitexact",
          "-flags:v",
          "+bitexact",
          "-map_metadata",
          "-1",
          "-f",
          "mp4",
          out};
}

}  // namespace

VideoStream::VideoStream(const std::string& ffmpeg, int width, int height, double fps,
                         const std::string& out_path)
    : width_(width), height_(height), out_path_(out_path), tmp_path_(out_path + ".tmp") {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw Error("cannot make a pipe to ffmpeg: " + std::string(std::strerror(errno)));
  std::vector<std::string> args = ffmpeg_arguments(ffmpeg, width, height, fps, tmp_path_);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  const int rc = posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    pid_ = -1;
    throw Error("cannot run '" + ffmpeg + "' to encode " + out_path + ": " + std::strerror(rc));
  }
  pipe_ = fds[1];
}

VideoStream::~VideoStream() {
  if (pid_ < 0) return;
  kill(pid_, SIGKILL);
  stop();
  std::error_code ec;
  std::filesystem::remove(tmp_path_, ec);
}

void VideoStream::add(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw Error("a frame of another size than the video's " + out_path_);
  const uint8_t* p = frame.rgba.data();
  size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = write(pipe_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error("ffmpeg stopped reading the frames of " + out_path_);
    p += n;
    left -= size_t(n);
  }
}

// Closes the pipe and reaps ffmpeg into status_.
void VideoStream::stop() {
  if (pipe_ >= 0) close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  status_ = status;
}

void VideoStream::finish() {
  stop();
  std::error_code ec;
  if (!WIFEXITED(status_) || WEXITSTATUS(status_) != 0) {
    std::filesystem::remove(tmp_path_, ec);
    throw Error("ffmpeg failed to encode " + out_path_ + " (exit status " +
                std::to_string(WIFEXITED(status_) ? WEXITSTATUS(status_) : -1) + ")");
  }
  std::filesystem::rename(tmp_path_, out_path_, ec);
  if (ec) {
    std::filesystem::remove(tmp_path_, ec);
    throw Error("cannot rename '" + tmp_path_ + "' to '" + out_path_ + "': " + ec.message());
  }
}

}  // namespace shaker::render
