// The tweaks of a script (tweak.h) turned into what the clean-up adds (actor.h's
// CleanupAdditions), from the actions as placed: each tweak's canonical times through its
// action's clock (key-times and pauses) into animation time, so a tweak follows its action
// when its timing changes (thesis 7.4.2). Warp adjustments become a space-warp over the
// rough-cut (zero at the action's key-times either side), keys and nails constraints on it,
// time adjustments a monotone time-warp over the result (7.4.2.2). Runs no motion model and
// places nothing: the director's cheap path.
#pragma once

#include <span>

#include "script/actor.h"
#include "script/tweak.h"

namespace shaker::script {

// Throws shaker::Error naming the tweak (from 1) for an action the performance lacks, a
// canonical time outside the action's key-times, a time adjustment that would run time
// backwards or overlaps another, and two warp adjustments on one curve at one time.
CleanupAdditions tweak_cleanup(const ActorModel& actor, const ActorState& state,
                               std::span<const Tweak> tweaks, double fps);

}  // namespace shaker::script
