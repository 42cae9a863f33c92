// A base motion as a clip-primitive (thesis 4.3.1): keys become a KeyframedPrimitive (spherical
// cubics through each bodypart's keys, a Catmull-Rom root translation), frames a
// SampledPrimitive. Both define every bodypart-group; bodyparts a base motion never poses stay at
// rest. And the other way, for importers: a pose as one frame of native DOFs in file units.
#pragma once

#include <span>
#include <vector>

#include "clip/clip.h"
#include "style/style.h"

namespace shaker {

// Throws shaker::Error when the base motion does not fit the model (bodyparts, DOF counts) or
// still has key goals (ik/key_goals.h turns them into joint values); the clip constructors
// reject non-finite or misordered times.
ClipPtr base_motion_clip(const BaseMotion& base_motion, const CharacterModel& model);

// The rotation of one bodypart from its native DOFs in file units (degrees; for the root the
// rotation-vector part, values 3..5).
Quat joint_value_rotation(const CharacterModel& model, int bodypart, std::span<const double> dofs);

// Every bodypart, in the model's order: the channels of a full-body frame.
std::vector<int> all_channels(const CharacterModel& model);

// One frame of SampledCurves: the native DOFs of `channels` in `pose` (metres and degrees).
// Joints are not clamped; clamp_pose() the pose first when it may leave the limits.
std::vector<double> frame_from_pose(const CharacterModel& model, const Pose& pose,
                                    std::span<const int> channels);

}  // namespace shaker
