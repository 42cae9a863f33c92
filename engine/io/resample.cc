#include "io/resample.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

SampledFrames resample(const CharacterModel& model, const SampledFrames& frames, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps) || fps > 10000.0)
    throw Error("frame rate must be between 0 and 10000 fps, got " + std::to_string(fps));
  const SampledPrimitive clip(model, frames);
  const TimeInterval span = clip.interval();
  const int n = model.bodypart_count();
  SampledFrames out;
  out.fps = fps;
  out.start = span.start;
  out.groups = frames.groups;
  out.frame_count = int(std::floor(span.duration() * fps + 1e-9)) + 1;
  out.root.resize(out.frame_count);
  out.rotations.resize(size_t(out.frame_count) * n);
  Pose pose;
  for (int f = 0; f < out.frame_count; ++f) {
    clip.evaluate(out.start + f / fps, frames.groups, pose, nullptr);
    out.root[f] = pose.root;
    for (int b = 0; b < n; ++b)
      out.rotations[size_t(f) * n + b] =
          quat_log(joint_clamp_rotation(model.bodypart(b).joint, pose.rotations[b]));
  }
  return out;
}

}  // namespace shaker
