// Levelling the floor of a retargeted capture (CMU's is often tilted against the file's Y axis:
// the stance feet of 07_01.bvh climb 6 cm over a 3.7 m walk) and putting it at y = 0.
#pragma once

#include "io/retarget.h"

namespace shaker {

// A plane y = a + b x + c z is fitted to the lowest foot points of the frames where a foot is
// slow (least squares, twice, the second time without the points more than 2 cm off the first
// plane; only when the contacts spread over a metre, and only planes within 6 degrees of level);
// the motion and the source's foot points are rotated so the plane is level, then shifted so the
// floor (the median lowest point of the slow feet) is y = 0. Fills floor_height and
// floor_tilt_degrees of the report.
void level_floor(const CharacterModel& target, Retargeted& r);

}  // namespace shaker
