#include "clip/recorder.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

FrameRecorder::FrameRecorder(const CharacterModel& model, double fps, double start, int frame_count,
                             GroupSet groups)
    : model_(&model) {
  if (frame_count < 1) throw Error("recorder: needs at least one frame");
  if (!(fps > 0.0) || !std::isfinite(fps)) throw Error("recorder: frame rate must be positive");
  if (!std::isfinite(start)) throw Error("recorder: start time must be finite");
  if (groups == 0 || (groups & ~model.all_groups()) != 0)
    throw Error("recorder: group set is empty or names groups the model lacks");
  frames_.fps = fps;
  frames_.start = start;
  frames_.frame_count = frame_count;
  frames_.groups = groups;
  frames_.root.assign(frame_count, Vec3(0.0));
  frames_.rotations.assign(size_t(frame_count) * model.bodypart_count(), Vec3(0.0));
  recorded_.assign(frame_count, 0);
}

void FrameRecorder::record(int frame, const Pose& pose) {
  if (frame < 0 || frame >= frames_.frame_count) {
    throw Error("recorder: frame " + std::to_string(frame) + " outside 0.." +
                std::to_string(frames_.frame_count - 1));
  }
  const int n = model_->bodypart_count();
  frames_.root[frame] = pose.root;
  for (int b = 0; b < n; ++b)
    frames_.rotations[size_t(frame) * n + b] = quat_log(pose.rotations[b]);
  recorded_[frame] = 1;
}

void FrameRecorder::record_clip(const Clip& clip) {
  Pose p = model_->rest_pose();
  for (int f = 0; f < frames_.frame_count; ++f) {
    clip.evaluate(frames_.start + f / frames_.fps, frames_.groups, p);
    record(f, p);
  }
}

std::shared_ptr<const SampledPrimitive> FrameRecorder::finish() const {
  for (int f = 0; f < frames_.frame_count; ++f) {
    if (!recorded_[f]) throw Error("recorder: frame " + std::to_string(f) + " was never recorded");
  }
  return std::make_shared<const SampledPrimitive>(*model_, frames_);
}

}  // namespace shaker
