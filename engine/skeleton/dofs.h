// Conversion between a pose (quaternions) and the character's native DOF vector (thesis 4.2.1:
// each joint converts to and from its native DOFs). Layout: bodyparts in order, each
// dof_count(joint) values; the root's are translation then exponential map.
#pragma once

#include <span>

#include "skeleton/character_model.h"

namespace shaker {

void pose_to_dofs(const CharacterModel& model, const Pose& pose, std::span<double> dofs);
void dofs_to_pose(const CharacterModel& model, std::span<const double> dofs, Pose& pose);

// Clamps every joint of the pose to its limits; returns the number of joints that moved.
int clamp_pose(const CharacterModel& model, Pose& pose);
// True when every joint of the pose lies within its limits.
bool pose_within_limits(const CharacterModel& model, const Pose& pose, double tolerance = 1e-9);

}  // namespace shaker
