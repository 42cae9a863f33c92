// Per-group pose arithmetic shared by the blending clips (blend, mix, repeater): slerp of each
// rotation and lerp of the root translation, and the differential (additive) layer of thesis
// 4.3.3. Only the bodyparts of the given groups are written.
#pragma once

#include "skeleton/character_model.h"
#include "skeleton/pose.h"

namespace shaker {

// out = (1 - w) a + w b on every curve of `groups` (slerp for rotations); w = 0 and w = 1 copy
// a and b exactly.
void blend_poses(const CharacterModel& model, GroupSet groups, const Pose& a, const Pose& b,
                 double w, Pose& out);

// out = base + w (cur - ref) on every curve of `groups`: rotations d^w * base with
// d = cur * ref^-1, the root translation base + w (cur - ref).
void add_pose_difference(const CharacterModel& model, GroupSet groups, const Pose& base,
                         const Pose& cur, const Pose& ref, double w, Pose& out);

// The ease-in/ease-out blend weight of a Hermite from 0 to 1 with end slopes m0, m1 (in units of
// the normalised parameter) at s in [0, 1], clamped outside.
double blend_weight(double s, double m0 = 0.0, double m1 = 0.0);

}  // namespace shaker

namespace shaker {

// Copies the curves of `groups` from `src` into `out`.
void copy_groups(const CharacterModel& model, GroupSet groups, const Pose& src, Pose& out);

}  // namespace shaker
