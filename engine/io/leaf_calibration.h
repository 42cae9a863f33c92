// A leaf whose source zero is not ours, found from the motion. The CMU hand is one marker on
// the back of the hand against the wrist's two: over whole trials the shared captures hold each
// hand 25 to 50 degrees off its forearm's line in the plane of the palm, opposite ways on the two
// hands (so no posture), beyond the wrist's deviation range in nearly every frame. The rest
// alignment cannot see it (the offsets put the hand on the forearm's line); the motion can.
//
// Where a leaf lies beyond its joint's limits in more than half the frames, its alignment is
// turned by the smallest shift of each native DOF that brings the middle 90% of its frames within
// the limits (or centres them on the range when they are wider than it); a leaf within its
// limits most of the time is left alone, however far single frames go.
#pragma once

#include <vector>

#include "core/math.h"
#include "skeleton/joint.h"

namespace shaker {

// `relative[f]` is the leaf's rotation against its parent in frame f (with the rest alignment
// applied). Returns the turn to append to the leaf's alignment (A_b * turn), identity when none.
Quat leaf_calibration(const Joint& joint, const std::vector<Quat>& relative);

}  // namespace shaker
