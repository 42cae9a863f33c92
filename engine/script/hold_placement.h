// The director's hold stage (thesis 6.3.2): after level 0 and the layers, each hold of the script
// keeps its groups in the pose its action reached at a key-time — a clip-hold of the rough-cut
// on the next free level — across the actions after it, until the end of the action that
// releases it, then a resumption hands them back to the motion beneath. The actions beneath let
// go of their invariants on those groups while it holds.
#pragma once

#include "script/director.h"

namespace shaker::script {

// Places script.holds[index] on the rough-cut in `state`. Throws shaker::Error for an action
// that does not exist, a release that is not a later action, a key-time the action lacks, and a
// hold that would last less than a frame.
void place_hold(const Script& script, int index, const DirectorOptions& options,
                DirectorState& state);

// Every hold of the script; names the hold on failure.
void place_holds(const Script& script, const DirectorOptions& options, DirectorState& state);

}  // namespace shaker::script
