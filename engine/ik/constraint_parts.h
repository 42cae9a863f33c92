// The constraints active at one frame, split into parts that share no bodypart-group, for the
// constraint engine (constraint_engine.h): each part can be solved with only its own groups
// live, one after another, so that a layered action's hand on the arm's groups (thesis 6.2) does
// not drag the root that the underlying walk's planted feet hang from. Constraints that all
// reach the root share its group and are one part.
#pragma once

#include <span>
#include <vector>

#include "ik/constraint_engine.h"

namespace shaker::ik {

struct ConstraintPart {
  GroupSet groups = kNoGroups;
  std::vector<ConstraintPtr> constraints;  // in the order given
};

// The parts of the constraints with chosen[i] != 0, in the order of each part's first
// constraint. `chosen` has one entry per constraint.
void split_parts(std::span<const TimedConstraint> constraints, std::span<const char> chosen,
                 std::vector<ConstraintPart>& parts);

}  // namespace shaker::ik
