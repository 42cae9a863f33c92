// Forward kinematics of a character model in a pose (thesis 4.1.1): world transforms of every
// bodypart in one pass, world positions of body points, the centre of mass.
#pragma once

#include <span>

#include "skeleton/character_model.h"

namespace shaker {

// out[i] maps bodypart i's frame to the world; out must hold bodypart_count() transforms.
void world_transforms(const CharacterModel& model, const Pose& pose, std::span<Transform> out);

// World position of `local` (in bodypart's frame) by walking up the hierarchy only.
Vec3 world_point(const CharacterModel& model, const Pose& pose, int bodypart, const Vec3& local);
Vec3 handle_position(const CharacterModel& model, const Pose& pose, const Handle& handle);

// Mass-weighted mean of the shape centres, from precomputed world transforms.
Vec3 centre_of_mass(const CharacterModel& model, std::span<const Transform> world);
Vec3 centre_of_mass(const CharacterModel& model, const Pose& pose);

}  // namespace shaker
