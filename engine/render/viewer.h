// The windowed viewer (issue 4): a GLFW window with a Vulkan swapchain showing a FrameSequence
// through the same Renderer (pipelines, passes, frame code) as the headless path; each frame's
// resolved image is blitted to the swapchain image. Controls (kViewerKeys): space play/pause,
// left/right step, [ ] a second back/forward, home/end, drag along the bottom strip to scrub,
// left-drag orbit, right- or middle-drag pan, wheel zoom, tab/shift-tab next/previous actor,
// c next camera, f reset the camera, escape quits.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/frame_sequence.h"
#include "render/image.h"
#include "render/instances.h"
#include "render/validation.h"
#include "render/viewer_state.h"

namespace shaker::render {

struct ViewerOptions {
  std::string device;  // as GpuOptions::device
  bool validation = false;
  int width = 1280, height = 720;
  std::string title = "shaker";
  bool start_playing = true;
  Vec3 light = light_direction();  // as RenderSettings
  double light_intensity = 1.0;
};

inline constexpr const char* kViewerKeys =
    "space play/pause, left/right step, [ ] one second, home/end, drag the bottom strip to "
    "scrub, left-drag orbit, right-drag pan, wheel zoom, tab/shift-tab next/previous actor, c "
    "next camera, f reset camera, escape quit";

class Viewer {
 public:
  // Opens the window and the Vulkan context presenting to it. Throws shaker::Error when there is
  // no display (suggesting the headless path), when GLFW finds no Vulkan loader or driver
  // (naming the package), or when no device can present to the window.
  Viewer(const FrameSequence& seq, const std::vector<Camera>& cameras, const ViewerOptions& o);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Handles pending input, advances playback by the wall-clock time since the last call, draws
  // and presents one frame. Returns false once the window is closed (Escape or its close box).
  bool draw_frame();
  // draw_frame() until the window closes.
  void run();

  ViewerState& state();
  // Asks the window system for a new window size (as a user dragging its border would); the
  // swapchain and the renderer follow on the next draw_frame().
  void resize_window(int width, int height);
  // The window's contents as the X server holds them (what was presented), read with
  // XGetImage once the device is idle.
  Image screenshot() const;
  // The validation messages so far (empty without options.validation).
  std::vector<std::string> validation_messages() const;
  // The log itself, alive past the viewer for the messages its destruction raises (null without
  // options.validation).
  std::shared_ptr<const ValidationLog> validation_log() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Throws the viewer's "no display" error (suggesting the headless path) when DISPLAY is unset,
// so that a command can fail before it loads anything.
void require_display();

// Opens a Viewer and runs it until it is closed.
void run_viewer(const FrameSequence& seq, const std::vector<Camera>& cameras,
                const ViewerOptions& options);

}  // namespace shaker::render
