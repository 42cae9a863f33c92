// Combining weighted base motions (thesis 5.2.2.1 steps 2-4): temporal alignment by
// time-warping each base motion's key-times onto the weighted mean key-times, then a tree of
// constant-weight clip-mixes (a chain of binary slerps, 5.3.2.2) that is the convex combination
// of the weights. The result starts its first key-time at `start_time`.
#pragma once

#include <span>
#include <vector>

#include "clip/clip.h"
#include "style/style.h"

namespace shaker::motion {

struct WeightedClip {
  ClipPtr clip;
  std::span<const KeyTime> key_times;  // seconds of `clip`, the same names in every input
  double weight = 0.0;
};

struct BlendedMotion {
  ClipPtr clip;
  std::vector<KeyTime> key_times;  // seconds of animation time
};

// The weighted mean of the inputs' key-times, shifted so that the first is at start_time.
std::vector<KeyTime> blend_key_times(std::span<const WeightedClip> inputs, double start_time);

// Every input retimed onto `key_times` (the blend's, usually blend_key_times() adjusted by the
// model's timing parameters) and mixed. Throws shaker::Error for no inputs, weights that are
// negative or do not sum to 1 (within 1e-9), or key-times that differ in count or names.
BlendedMotion blend_base_motions(std::span<const WeightedClip> inputs,
                                 std::span<const KeyTime> key_times);

// Key-times moved onto the frames of a final-cut at `fps` whose frame 0 is at `start` (the
// nearest frame each, strictly increasing: a key-time that would share its predecessor's frame
// goes one frame later). Goals are then met at a frame, not between two (thesis 5.1.1.3:
// animation time counts frames). Throws shaker::Error for a rate that is not positive.
void snap_to_frames(std::vector<KeyTime>& key_times, double start, double fps);

// One clip retimed so that its key-times play at `target` (same count).
ClipPtr retime(const ClipPtr& clip, std::span<const KeyTime> key_times,
               std::span<const KeyTime> target);

}  // namespace shaker::motion
