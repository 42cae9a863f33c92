// A synthetic rest frame at the start of a BVH file, recognised by its content whatever the
// skeleton's naming: the cgspeed converter adds a T-pose as frame 0, Daz/Poser exports start in
// their rest pose (13_11.bvh, and eases out of it over four frames); kept, the motion pops (39
// degrees of root turn in one frame on one such trial) into its first captured frame.
#pragma once

#include "io/bvh.h"

namespace shaker {

struct RestFrameCriteria {
  double max_joint_degrees = 25.0;     // every joint of frame 0 this close to its zero rotation
  double min_jump_degrees = 10.0;      // the joints' frame 0 -> 1 jump at least this large, or
  double min_root_jump_degrees = 5.0;  // the root's turn at least this large,
  double jump_ratio = 4.0;             // and this many times the largest that follows
  double window_seconds = 0.1;         // (over this long)
  // After the rest frame, frames whose joints move this many times faster than the median over
  // the trial's first second are the converter's ease out of it (within window_seconds).
  double ease_ratio = 4.0;
};

// The frames to drop at the start: 0, or the synthetic rest frame 0 and the frames easing out
// of it. Frame 0 is synthetic when it is rest-like (every joint within max_joint_degrees of its
// zero rotation) and either jumps to frame 1 (the joints' jump is the 75th percentile over them
// of their rotation change: a few fingers' noise is no jump) or was typed in (every rotation a
// whole number of degrees, not all zero, the root unturned and where frame 1 has it: the
// cgspeed T-pose).
int synthetic_lead_in_frames(const BvhMotion& motion, const RestFrameCriteria& c = {});
bool has_synthetic_first_frame(const BvhMotion& motion, const RestFrameCriteria& c = {});

}  // namespace shaker
