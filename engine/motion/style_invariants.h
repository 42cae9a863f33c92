// A style's extra invariants (thesis 5.1.1.2: "adding or deleting invariants" per style) as the
// action's invariants: aim and position/orientation invariants on body points, in canonical
// time, their world values read from the motion at the start of their interval, mirrored with
// the motion when the action uses the other hand.
#pragma once

#include <span>
#include <vector>

#include "clip/clip.h"
#include "motion/invariant.h"
#include "style/style.h"

namespace shaker::motion {

std::vector<ActionInvariant> style_invariants(const CharacterModel& model, const Style& style,
                                              const Clip& motion,
                                              std::span<const KeyTime> key_times, bool mirrored);

}  // namespace shaker::motion
