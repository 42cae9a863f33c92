// Resampling sampled frames to another frame rate: slerp between the surrounding source frames
// (as a SampledPrimitive evaluates, without copying the frames into one), then each joint projected
// back onto its DOFs and limits, since slerp between two limited rotations can leave a pivot's
// plane.
#pragma once

#include "clip/sampled_primitive.h"

namespace shaker {

// Frames at `fps` over the same interval (the last frame at or before the source's end).
SampledFrames resample(const CharacterModel& model, const SampledFrames& frames, double fps);

}  // namespace shaker
