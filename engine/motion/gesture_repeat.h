// Repetition for gestures (thesis 5.2.2 step 5, for one base motion): the cycle a base motion
// performs between two of its key-times (a fist shaken, a breath panted, a foot stomped) played
// `cycles` times in a row. The cycle is authored to end in the pose it began with; each seam is
// bridged by a short Hermite (pose and velocity of the outgoing cycle to those of the incoming
// one) so the repetition stays C1 where the authored tangents differ. Key-times after the cycle
// shift by the extra cycles, and a foot's phases inside the cycle are repeated in each.
#pragma once

#include <span>
#include <vector>

#include "clip/clip.h"
#include "motion/footsteps.h"

namespace shaker::motion {

// A cycle between key-times `from` < `to` (indices), played `cycles` >= 1 times.
struct GestureRepeat {
  int from = 0;
  int to = 0;
  int cycles = 1;
};

// `clip` (in animation time, its key-times `key_times`) with the cycle repeated: the extra
// cycles follow the first, the rest of the clip after them. Throws shaker::Error for indices
// outside the key-times or not increasing, or fewer than one cycle.
ClipPtr repeat_cycle(const ClipPtr& clip, std::span<const KeyTime> key_times,
                     const GestureRepeat& repeat);

// The key-times of the repeated clip: those from `to` on shifted by the extra cycles.
std::vector<KeyTime> repeated_key_times(std::span<const KeyTime> key_times,
                                        const GestureRepeat& repeat);

// The phases of the repeated motion, in its canonical time (`key_times` those of one cycle):
// phases before the cycle unchanged, the part inside it once per cycle at the same times in each,
// those after it shifted, and phases that meet across a seam in the same state joined into one
// (one plant, not two). Key-times inside the cycle stay in its first repetition.
std::vector<FootPhase> repeated_phases(std::span<const FootPhase> phases,
                                       std::span<const KeyTime> key_times,
                                       const GestureRepeat& repeat);

}  // namespace shaker::motion
