// What the viewer shows, apart from the window: the current frame, playing or paused, the camera
// the user steers (orbit, pan, zoom about a target), which of the sequence's cameras it starts
// from and which actor it follows. Plain state and small operations, so every control is tested
// without a display; viewer.cc only maps keys and the mouse onto these.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/frame_sequence.h"

namespace shaker::render {

// A camera orbiting `target`: yaw about +Y (0 looks along -Z, from +Z), pitch above the horizon,
// both in radians, at `distance` metres.
struct OrbitCamera {
  Vec3 target{0.0, 1.0, 0.0};
  double yaw = 0.0;
  double pitch = 0.2;
  double distance = 5.0;
  double fov_deg = 40.0;
};

// The orbit that reproduces a resolved view (eye and target).
OrbitCamera orbit_from_view(const CameraView& view, double fov_deg);
Vec3 orbit_eye(const OrbitCamera& o);

class ViewerState {
 public:
  // Validates the sequence and the cameras (at least one, as write_frames does).
  ViewerState(const FrameSequence& seq, std::vector<Camera> cameras);

  int frame() const { return frame_; }
  int frame_count() const { return seq_.frame_count; }
  double fps() const { return seq_.fps; }
  bool playing() const { return playing_; }
  int camera_index() const { return camera_; }
  const Camera& camera() const { return cameras_[camera_]; }
  // The actor the camera follows, or -1 for the sequence camera's own framing.
  int followed_actor() const { return follow_; }
  bool user_camera() const { return orbit_.has_value(); }

  void toggle_play() { playing_ = !playing_; }
  // Advances playback by `seconds` of wall-clock time when playing, looping at the end.
  void advance(double seconds);
  // Pauses and moves by `frames` (negative backwards), clamped to the sequence.
  void step(int frames);
  // Pauses and jumps to the frame at `fraction` (0..1, clamped) of the sequence: the scrub bar.
  void scrub(double fraction);
  void first_frame();
  void last_frame();

  // Camera controls; the first one turns the sequence camera into an orbit about its target.
  // Orbit by radians; pan by fractions of the view's height; zoom by steps (positive closer).
  void orbit(double dyaw, double dpitch);
  void pan(double dx, double dy);
  void zoom(double steps);
  // Back to the sequence camera `index` (cycled), dropping the user's orbit and the followed
  // actor.
  void next_camera(int delta);
  // Follows the next (delta > 0) or previous actor of the current frame; after the last one
  // comes the whole group (-1) again.
  void next_actor(int delta);
  void reset_camera();

  // The current frame's list with the viewer's notes (state, keys) added, and the view of it
  // for an image of the given aspect ratio. Until the user steers, the view is the sequence
  // camera's, computed exactly as the frame writer does.
  DrawList frame_list() const;
  CameraView view(const DrawList& list, double aspect);

  // "[######....] 12/90 playing" and the key help line.
  std::vector<std::string> notes() const;

 private:
  void take_control();

  FrameSequence seq_;
  std::vector<Camera> cameras_;
  std::vector<SequenceFraming> framings_;
  int frame_ = 0;
  bool playing_ = false;
  double clock_ = 0.0;  // seconds into the sequence while playing
  int camera_ = 0;
  int follow_ = -1;
  std::optional<OrbitCamera> orbit_;
  CameraView last_view_;
  double last_aspect_ = 16.0 / 9.0;
  Vec3 follow_offset_{0.0};  // pan while following: added to the actor's centre
};

}  // namespace shaker::render
