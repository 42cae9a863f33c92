// MJCF (MuJoCo's XML) export of a character model for robotics tools: one body per bodypart
// nested as the hierarchy, the root a free joint, ball joints as MuJoCo ball joints (the limit
// a cone at the largest swing bound, since MuJoCo cannot express swing-twist ellipses), hinges
// as one hinge and pivots and elbows as two hinges in the order of their axes (MuJoCo applies a
// body's joints in order, R = R(a) * R(b), as ours), masses and inertias from humanoid.md's mass
// model, and a site at each of the model's handles ("L_Foot.heel"). Y is up, so gravity is -Y.
#pragma once

#include <string>

#include "skeleton/character_model.h"

namespace shaker {

// MuJoCo joint names: the bodypart's name, plus "_x"/"_y"/"_z" for each hinge of a hinge, pivot
// or elbow (so "L_Forearm_x", "L_Forearm_y").
std::string mjcf_joint_name(const CharacterModel& model, int bodypart, int dof);

std::string format_mjcf(const CharacterModel& model);

}  // namespace shaker
