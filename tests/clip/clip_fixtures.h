// Motions built in the tests from formulas (keyframed and sampled primitives on the canonical
// humanoid), and pose comparisons.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "clip/keyframed_primitive.h"
#include "clip/sampled_primitive.h"
#include "skeleton/humanoid.h"

namespace shaker::test {

inline const CharacterModel& H() { return humanoid(); }

// A fixed, well-spread rotation axis per bodypart.
inline Vec3 axis_of(int b) {
  return glm::normalize(Vec3(std::sin(1.3 * b + 1.0), std::cos(0.7 * b), std::sin(2.1 * b + 0.5)));
}

// Every bodypart swinging about its own axis, the root walking forward along +z at `speed`.
inline Quat swing(int b, double t, double phase = 0.0, double amp = 0.5) {
  return quat_exp(axis_of(b) * (amp * std::sin(2.0 * kPi * t + 0.4 * b + phase)));
}
inline Vec3 walk_root(double t, double speed = 1.0) {
  return Vec3(0.05 * std::sin(2.0 * kPi * t), 1.0 + 0.02 * std::cos(4.0 * kPi * t), speed * t);
}

// Keys every `dt` seconds over [0, duration] of swing() / walk_root().
inline std::shared_ptr<const KeyframedPrimitive> keyframed_motion(double duration = 1.0,
                                                                  double dt = 0.125,
                                                                  double phase = 0.0,
                                                                  GroupSet groups = 0) {
  const CharacterModel& h = H();
  KeyframedCurves c;
  c.groups = groups ? groups : h.all_groups();
  c.rotations.resize(h.bodypart_count());
  const int n = int(std::lround(duration / dt));
  for (int i = 0; i <= n; ++i) {
    const double t = i * dt;
    c.root.times.push_back(t);
    c.root.values.push_back(walk_root(t));
    for (int b = 0; b < h.bodypart_count(); ++b) {
      c.rotations[b].times.push_back(t);
      c.rotations[b].values.push_back(swing(b, t, phase));
    }
  }
  return std::make_shared<const KeyframedPrimitive>(h, std::move(c));
}

// Frames of swing() / walk_root() at `fps`.
inline SampledFrames sampled_frames(double fps, int frames, double phase = 0.0) {
  const CharacterModel& h = H();
  SampledFrames f;
  f.fps = fps;
  f.frame_count = frames;
  f.groups = h.all_groups();
  for (int i = 0; i < frames; ++i) {
    const double t = i / fps;
    f.root.push_back(walk_root(t));
    for (int b = 0; b < h.bodypart_count(); ++b)
      f.rotations.push_back(quat_log(swing(b, t, phase)));
  }
  return f;
}
inline std::shared_ptr<const SampledPrimitive> sampled_motion(double fps = 30.0, int frames = 31,
                                                              double phase = 0.0) {
  return std::make_shared<const SampledPrimitive>(H(), sampled_frames(fps, frames, phase));
}

// Largest rotation angle (rad) and root distance (m) between two poses over the groups.
inline double pose_distance(const Pose& a, const Pose& b, GroupSet groups = ~0u) {
  const CharacterModel& h = H();
  double d = 0.0;
  for (int p = 0; p < h.bodypart_count(); ++p) {
    if (has_group(groups, h.bodypart(p).group))
      d = std::max(d, angle_between(a.rotations[p], b.rotations[p]));
  }
  if (has_group(groups, root_group(h))) d = std::max(d, glm::length(a.root - b.root));
  return d;
}

// Its operand, counting its evaluations (to show what an operator reads how often).
class CountingClip final : public Clip {
 public:
  explicit CountingClip(ClipPtr clip) : Clip(clip->model()), clip_(std::move(clip)) {}
  TimeInterval interval() const override { return clip_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below) const override {
    return clip_->defined_groups(t, below);
  }
  void evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const override {
    ++evaluations;
    clip_->evaluate(t, groups, out, below);
  }
  mutable int evaluations = 0;

 private:
  ClipPtr clip_;
};

inline Pose pose_of(const Clip& c, double t) {
  Pose p = H().rest_pose();
  c.pose(t, p);
  return p;
}

}  // namespace shaker::test
