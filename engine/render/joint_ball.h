// The balls the renderer draws at joints (issue 10's legibility): an ellipsoid narrows to a
// point where it meets the next bodypart's, leaving a pinch at elbows, wrists, knees and
// ankles; a ball at each joint an ellipsoid meets closes it, smaller than the thinnest
// ellipsoid there so it never bulges out of the limb. The ball belongs to the child bodypart.
// Shared by the instances and the keypoints, whose joint points lie at the balls' centres.
#pragma once

#include "skeleton/character_model.h"

namespace shaker::render {

// The radius of the ball at bodypart `child`'s joint (metres); 0 for the root and where only
// boxes meet.
double joint_ball_radius(const CharacterModel& model, int child);

}  // namespace shaker::render
