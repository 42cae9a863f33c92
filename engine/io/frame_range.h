// Stretches of sampled frames for the clean's stages (io/floor_lift.h, io/pop_repair.h), which
// solve or measure a few frames at a time, and the check of the frames they are given.
#pragma once

#include <string>

#include "clip/sampled_primitive.h"
#include "skeleton/character_model.h"

namespace shaker {

// Frames first..last (inclusive, within the motion) as a motion of their own starting at 0.
SampledFrames frame_range(const SampledFrames& frames, int first, int last);

// Throws shaker::Error "STAGE: expected the WHAT as N poses of ..." unless `frames` holds one pose
// of `model` per frame, defining every group, at a positive finite rate.
void check_model_frames(const CharacterModel& model, const SampledFrames& frames,
                        const std::string& stage, const std::string& what);

}  // namespace shaker
