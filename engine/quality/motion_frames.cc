// Sampling a clip into frames, and the frames' forward kinematics.
#include <cmath>

#include "core/error.h"
#include "quality/measures.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::quality {

MotionFrames sample_clip(const Clip& clip, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw Error("quality: frame rate " + format_number(fps) + " is not positive and finite");
  const TimeInterval iv = clip.interval();
  if (!std::isfinite(iv.start) || !std::isfinite(iv.end) || iv.end < iv.start)
    throw Error("quality: clip interval " + format_number(iv.start) + ".." + format_number(iv.end) +
                " s is not a finite span");
  // The constraint engine's frame count: a final-cut sampled here gives back its own frames.
  const double count = std::floor(iv.duration() * fps + 1e-9) + 1.0;
  if (count > kMaxSampledFrames)
    throw Error("quality: a clip of " + format_number(iv.duration()) + " s at " +
                format_number(fps) + " fps has more than " + std::to_string(kMaxSampledFrames) +
                " frames");
  const CharacterModel& model = clip.model();
  MotionFrames out{&model, fps, iv.start, {}};
  out.poses.reserve(size_t(count));
  Pose pose = model.rest_pose();
  for (int f = 0; f < int(count); ++f) {
    const double t = iv.start + f / fps;
    if (!clip.full_complement(t))
      throw Error("quality: the clip lacks some bodypart-groups of '" + model.class_name() +
                  "' at " + format_number(t) + " s (frame " + std::to_string(f) + ")");
    clip.pose(t, pose);
    out.poses.push_back(pose);
  }
  return out;
}

MotionGeometry::MotionGeometry(const MotionFrames& motion)
    : model_(motion.model),
      frames_(int(motion.poses.size())),
      bodyparts_(motion.model->bodypart_count()),
      world_(size_t(frames_) * bodyparts_) {
  for (int f = 0; f < frames_; ++f) {
    world_transforms(*model_, motion.poses[f],
                     std::span<Transform>(world_.data() + size_t(f) * bodyparts_, bodyparts_));
  }
}

}  // namespace shaker::quality
