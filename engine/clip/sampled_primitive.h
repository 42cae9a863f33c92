// Clip-primitive from sampled frames (thesis 4.3.1, A.2): motion capture or a recorded
// final-cut. Rotations are given and kept as exponential maps (the compact form styles and
// recordings carry) and evaluated by slerp between the two surrounding frames. Evaluation is
// trig-bound, so construction decodes the quaternions and each frame-to-frame arc's angle once
// (48 bytes per sample beside the 24 of the exponential map), leaving one sincos per slerp; the
// root translation is interpolated linearly.
#pragma once

#include <vector>

#include "clip/clip.h"

namespace shaker {

struct SampledFrames {
  double fps = 30.0;
  double start = 0.0;  // time of frame 0, seconds
  int frame_count = 0;
  GroupSet groups = 0;          // groups the frames define
  std::vector<Vec3> root;       // frame_count root translations
  std::vector<Vec3> rotations;  // frame_count * bodypart_count rotation vectors, frame-major
};

class SampledPrimitive final : public Clip {
 public:
  // Validates sizes, a positive finite frame rate, at least one frame, finite values and groups
  // known to the model; throws shaker::Error otherwise.
  SampledPrimitive(const CharacterModel& model, SampledFrames frames);

  TimeInterval interval() const override;
  GroupSet defined_groups(double, const BelowLevels* = nullptr) const override {
    return frames_.groups;
  }
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const override;
  Vec3 translation(double t, const BelowLevels* below = nullptr) const override;

  const SampledFrames& frames() const { return frames_; }
  double frame_time(int frame) const { return frames_.start + frame / frames_.fps; }

 private:
  // Frame index and fraction of t, clamped to the frames.
  void locate(double t, int& i, double& f) const;

  SampledFrames frames_;
  // Slerp from frame i to i + 1 of one bodypart: q(f) = a cos(f theta) + perp sin(f theta) / s,
  // perp = b - a (a . b), s = |perp|.
  Quat slerp_frames(size_t i, size_t n, int bodypart, double f) const;

  struct Arc {
    double theta = 0.0;    // angle between the frames' quaternions (0 when nearly equal)
    double inv_sin = 0.0;  // 1 / |perp|
  };
  std::vector<Quat> quats_;  // decoded rotations, frame-major, hemisphere-aligned in time
  std::vector<Arc> arcs_;    // the arc from each frame to the next, frame-major
};

}  // namespace shaker
