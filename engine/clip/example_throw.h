// A throw-like clip expression after thesis figure 5-3, over synthetic sampled base motions:
// the fixture of the clip benchmarks (`shaker bench clip`, bench/clip_bench.cc) and a smoke
// test of the whole operator set working together. The real throw is the motion-model
// module's; this one only has its shape:
//   1 four base motions (near, far, up, down), sampled at 50 fps
//   2 time-warps resampling them to the canonical duration
//   3 pivots aligning their starting positions and facings
//   4 time-warps aligning their key-times (windup, release, follow-through)
//   5-6 mixes: near/far by distance, then with up (or down) by elevation
//   7 two pivots placing the result facing the start and the throwing direction
//   8 a blend stepping from the first into the second
//   9 a space-warp aiming the throwing arm at windup and release (IK-like key poses)
//   10 a time-warp dilating windup..follow-through
#pragma once

#include <array>

#include "clip/clip.h"

namespace shaker {

// Layer 1: the four sampled base motions (near, far, up, down).
std::array<ClipPtr, 4> make_example_throw_bases(const CharacterModel& model);

// Layers 2-10 over the base motions (cheap: what a motion model rebuilds on every execution).
ClipPtr make_example_throw(const std::array<ClipPtr, 4>& bases);

}  // namespace shaker
