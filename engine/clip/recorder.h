// Records a clip-primitive frame by frame from poses of a character model (thesis A.2
// TakeSnapshot): how the constraint engine builds an actor's final-cut.
#pragma once

#include <memory>

#include "clip/sampled_primitive.h"

namespace shaker {

class FrameRecorder {
 public:
  FrameRecorder(const CharacterModel& model, double fps, double start, int frame_count,
                GroupSet groups);

  // Stores `pose` as frame `frame` (0-based); frames may be recorded in any order and from
  // several threads, each to a different frame.
  void record(int frame, const Pose& pose);
  // Samples `clip` at every frame time.
  void record_clip(const Clip& clip);

  // The recorded clip; throws if a frame was never recorded.
  std::shared_ptr<const SampledPrimitive> finish() const;

 private:
  const CharacterModel* model_;
  SampledFrames frames_;
  std::vector<char> recorded_;
};

}  // namespace shaker
