// A style's gait (thesis 5.2.2 step 5): its cyclic base motion — one gait cycle, from a left
// heel-strike (`cycle`) to the next (`repeat`), captured inside a longer walk so that it carries
// some run-off before and after — repeated by a clip-repeater that overlaps the run-offs and
// clip-blends each repetition into the next, turned so that it walks along +Z. The footstep
// events of one cycle, repeated with it, say when each foot lifts, strikes and is flat.
#pragma once

#include <vector>

#include "clip/clip.h"
#include "motion/footsteps.h"
#include "motion/prepared_style.h"

namespace shaker::motion {

// One footstep event of the repeated walk, seconds of the straight walk's time.
struct GaitEvent {
  int foot = 0;
  FootState next = FootState::kFree;  // the state the foot enters
  double time = 0.0;
};

struct Gait {
  ClipPtr straight;               // the repeated cycle along +Z, root facing +Z
  double period = 0.0;            // seconds from `cycle` to `repeat`
  double stride = 0.0;            // metres the root advances per period
  double first_cycle = 0.0;       // the straight walk's time of the first `cycle`
  std::vector<GaitEvent> events;  // every cycle's, in time order
  int cycles = 0;
};

// The gait of `cycle` (a base motion with key-times start cycle repeat end and its footsteps),
// repeated `cycles` times. Throws shaker::Error when the run-offs are longer than half the
// cycle or a cycle has no footsteps.
Gait make_gait(const PreparedBaseMotion& cycle, int cycles);

}  // namespace shaker::motion
