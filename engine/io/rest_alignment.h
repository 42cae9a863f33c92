// The rest-pose alignment of a retargeting: per target bodypart, the rotation taking our
// segment's rest direction onto its source segment's, so that W_b = G_source * A_b points our
// segment where the source's points (the source's rest is the zero-rotation pose of its offsets,
// a T-pose for the CMU skeletons; ours stands with the arms down).
#pragma once

#include <vector>

#include "core/math.h"
#include "io/bvh.h"
#include "io/joint_map.h"
#include "skeleton/character_model.h"

namespace shaker {

// One rotation per bodypart of `target` (identity for the root).
std::vector<Quat> rest_alignment(const BvhMotion& motion, const BoundJointMap& map,
                                 const CharacterModel& target);

}  // namespace shaker
