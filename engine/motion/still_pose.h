// One pose held still over an interval: the motion of `motionless` (the actor as it is) and the
// rest pose `rest` goes to. Recorded as a one-frame clip-primitive and held (clip/hold.h), so
// every instant evaluates to the same bits.
#pragma once

#include "clip/clip.h"

namespace shaker::motion {

// Throws shaker::Error for a pose that is not finite or an interval that ends before it starts.
ClipPtr still_pose(const CharacterModel& model, const Pose& pose, TimeInterval interval);

}  // namespace shaker::motion
