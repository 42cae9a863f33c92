// The rest-pose alignment of a retargeting: per target bodypart, the rotation A_b taking our
// segment's rest direction onto its source segment's, so that W_b = G_source * A_b points our
// segment where the source's points (the source's rest is the zero-rotation pose of its offsets,
// a T-pose for the CMU skeletons; ours stands with the arms down).
//
// A segment's direction comes from the joint positions the source has: the joint driving its
// mapped child (or, for a zero-length joint at the segment's far end, its nearest ancestor away
// from it); for a segment whose children are not mapped (head, hands, toes), the source joint's
// nearest descendants that are not at the joint (joints first, End Sites where no joint is), when
// they continue the segment (within kLeafAgreementDegrees of where the parent's alignment points
// ours: a Daz head's eyes, 29 degrees off, do not; a zeroed End Site gives nothing). A segment
// without a direction keeps its parent's alignment. The root turns only about the vertical, so
// the hip lines agree.
#pragma once

#include <vector>

#include "core/math.h"
#include "io/bvh.h"
#include "io/joint_map.h"
#include "skeleton/character_model.h"

namespace shaker {

inline constexpr double kLeafAgreementDegrees = 20.0;

enum class AlignedFrom {
  kChildJoint,   // the joint driving a mapped child
  kDescendants,  // a leaf's nearest descendants (joints or End Sites)
  kParent,       // no usable source direction: the parent's alignment
};

struct RestAlignment {
  std::vector<Quat> rotation;  // A_b per bodypart
  std::vector<AlignedFrom> from;
  // Per bodypart, degrees between our segment at the source's rest (A_b applied) and the source's
  // segment direction; for the root, between our spine and the source's; -1 where the source has
  // no direction for it. Large values say the rest poses disagree there.
  std::vector<double> residual_degrees;
};

RestAlignment rest_alignment(const BvhMotion& motion, const BoundJointMap& map,
                             const CharacterModel& target);

}  // namespace shaker
