#include "io/resample.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace shaker {

SampledFrames resample(const CharacterModel& model, const SampledFrames& frames, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps) || fps > 10000.0)
    throw Error("frame rate must be between 0 and 10000 fps, got " + std::to_string(fps));
  if (frames.frame_count < 1 || frames.root.size() != size_t(frames.frame_count) ||
      frames.rotations.size() != size_t(frames.frame_count) * model.bodypart_count())
    throw Error("resample: the frames do not match character '" + model.class_name() + "'");
  const int n = model.bodypart_count(), last = frames.frame_count - 1;
  SampledFrames out;
  out.fps = fps;
  out.start = frames.start;
  out.groups = frames.groups;
  out.frame_count = int(std::floor(last / frames.fps * fps + 1e-9)) + 1;
  out.root.resize(out.frame_count);
  out.rotations.resize(size_t(out.frame_count) * n);
  for (int f = 0; f < out.frame_count; ++f) {
    // Between source frames i and i + 1 at fraction u, as SampledPrimitive evaluates; a time
    // within 1e-9 frames of a source frame is that frame (120 to 30 fps picks every fourth).
    double x = std::min(double(last), f * frames.fps / fps);
    if (std::abs(x - std::round(x)) < 1e-9) x = std::round(x);
    const int i = std::min(last, int(std::floor(x)));
    const double u = x - i;
    const int j = u > 0.0 ? i + 1 : i;
    out.root[f] = frames.root[i] + (frames.root[j] - frames.root[i]) * u;
    const Vec3* a = &frames.rotations[size_t(i) * n];
    const Vec3* b = &frames.rotations[size_t(j) * n];
    for (int k = 0; k < n; ++k) {
      const Quat q = u > 0.0 ? slerp(quat_exp(a[k]), quat_exp(b[k]), u) : quat_exp(a[k]);
      out.rotations[size_t(f) * n + k] = quat_log(joint_clamp_rotation(model.bodypart(k).joint, q));
    }
  }
  return out;
}

}  // namespace shaker
