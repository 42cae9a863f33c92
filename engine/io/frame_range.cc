#include "io/frame_range.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

SampledFrames frame_range(const SampledFrames& frames, int first, int last) {
  const size_t n = frames.rotations.size() / size_t(frames.frame_count);
  SampledFrames out;
  out.fps = frames.fps;
  out.start = 0.0;
  out.frame_count = last - first + 1;
  out.groups = frames.groups;
  out.root.assign(frames.root.begin() + first, frames.root.begin() + last + 1);
  out.rotations.assign(frames.rotations.begin() + first * n,
                       frames.rotations.begin() + (last + 1) * n);
  return out;
}

void check_model_frames(const CharacterModel& model, const SampledFrames& f,
                        const std::string& stage, const std::string& what) {
  const size_t n = size_t(model.bodypart_count());
  if (f.frame_count < 0 || f.root.size() != size_t(f.frame_count) ||
      f.rotations.size() != size_t(f.frame_count) * n || f.groups != model.all_groups() ||
      !(f.fps > 0.0) || !std::isfinite(f.fps))
    throw Error(stage + ": expected the " + what + " as " + std::to_string(f.frame_count) +
                " poses of the " + std::to_string(n) + " bodyparts of '" + model.class_name() +
                "' defining every group, at a positive frame rate");
}

}  // namespace shaker
