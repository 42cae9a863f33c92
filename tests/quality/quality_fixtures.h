// Hand-made motions of the canonical humanoid for the metric tests: poses set directly, with
// answers known from the humanoid's geometry (at rest the soles lie on y = 0 and the heel and
// ball handles 20 mm above it).
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "quality/metrics.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::quality::test {

inline const CharacterModel& H() { return humanoid(); }

inline Pose rest() { return H().rest_pose(); }

// The rest pose moved by `offset`.
inline Pose moved(const Vec3& offset) {
  Pose p = rest();
  p.root += offset;
  return p;
}

inline MotionFrames motion_of(std::vector<Pose> poses, double fps = 30.0) {
  return MotionFrames{&H(), fps, 0.0, std::move(poses)};
}

// `frames` poses of the rest pose moved by step * f at frame f.
inline MotionFrames sliding(int frames, const Vec3& step) {
  std::vector<Pose> poses;
  for (int f = 0; f < frames; ++f) poses.push_back(moved(double(f) * step));
  return motion_of(std::move(poses));
}

inline Vec3 handle_at(const Pose& pose, const std::string& name) {
  return handle_position(H(), pose, H().handle(name));
}

inline Metrics measure(const MotionFrames& m, const std::vector<Plant>& plants = {},
                       const std::vector<Goal>& goals = {}, const MetricOptions& o = {}) {
  return measure_motion(m, plants, goals, o);
}

}  // namespace shaker::quality::test
