// A foot standing on its heel's nail with its ball free pitches with the leg's solve (issue 17):
// the heel held still, the hip's noise goes into the ankle and swings the ball about the heel
// (02_06's right ball at frame 491 at 30 fps: 12.6 mm in one frame between steps of 2.2 and 1.6,
// where the capture's ball steps 5.0). Over each stretch of a heel nail with the ball free, the
// ball's arm from the heel is smoothed (a moving mean over kPitchWindow each side), eased in and
// out at the stretch's ends, and the ball held on that path through the constraint engine.
#pragma once

#include <vector>

#include "clip/sampled_primitive.h"
#include "io/nail_ramps.h"
#include "skeleton/character_model.h"

namespace shaker {

inline constexpr double kPitchWindow = 0.1;  // seconds each side of a frame

struct HeelPitch {
  SampledFrames frames;  // the pinned frames with the stretches smoothed
  int smoothed = 0;      // stretches kept
  int dropped = 0;       // left out: unmet, a handle popping more, the sole deeper, a wide turn
};

// The stretches of `pinned` (the engine's final-cut for `foot`'s nails `runs`) where a heel nail
// holds and no ball nail does, at least 2 kPitchWindow + 1 frames long, solved through the
// engine moving `groups`. A stretch the leg cannot follow, around which the heel or the ball pops
// more (the quality module's pop ratio over it and 3 frames each side) than pinned, or 1 where that
// is smoother, that sinks the sole more than kRampSink deeper, or turns a joint more than
// kMaxRampTurn from `pinned`, keeps its pinned frames. Throws shaker::Error for a foot other than
// 0 or 1 and a run outside the frames.
HeelPitch smooth_heel_pitch(const CharacterModel& model, const SampledFrames& pinned, int foot,
                            const std::vector<NailRun>& runs, GroupSet groups, int threads = 1);

}  // namespace shaker
