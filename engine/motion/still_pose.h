// One pose held still over an interval: the motion of `motionless` (the actor as it is) and the
// rest pose `rest` goes to. Recorded as a one-frame clip-primitive and held (clip/hold.h), so
// every instant evaluates to the same bits.
#pragma once

#include <span>
#include <vector>

#include "clip/clip.h"
#include "motion/action.h"

namespace shaker::motion {

// Throws shaker::Error for a pose that is not finite or an interval that ends before it starts.
ClipPtr still_pose(const CharacterModel& model, const Pose& pose, TimeInterval interval);

// Bracketing keys on every group that hold the motion still over key-times [from, to] in the
// final-cut: at both ends and a frame inside each, so the clean-up's smooth displacement (a
// Catmull-Rom spline through its keys, clip/space_warp.h) is flat between them instead of
// bulging towards the keys of the action before. Just the two ends when the span is shorter
// than three frames.
std::vector<BracketTime> still_brackets(const CharacterModel& model,
                                        std::span<const KeyTime> key_times, int from, int to,
                                        double fps);

}  // namespace shaker::motion
