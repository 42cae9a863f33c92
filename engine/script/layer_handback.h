// When an action beneath a layer ends while the layer plays on (thesis 6.2.3.3; an interrupt
// cuts the action, or it ends and the next level-0 action begins), the layer's `under` moves to
// the action that now lies beneath it, and the groups on which that action's goals lie go back to
// it: a resumption on those groups alone, from where the transition into it begins, timed as a
// layer's resumption is (its end pose floats with the motion beneath, durations are sampled);
// the layer lets go of its invariants on them there, and the action beneath holds its own from
// the resumption's end. The layer keeps its other groups until its own resumption.
//   plan_handbacks   which level-0 actions begin under a placed layer, and the groups each takes;
//   place_handbacks  their resumptions on the rough-cut and the invariants handed over.
#pragma once

#include <span>
#include <vector>

#include "script/director.h"

namespace shaker::script {

// The level-0 actions after `under` beginning within `span` (the layer's, from its transition
// in to its last release), each with the groups of `groups` its goals due from its start to
// span's end lie on that no earlier one took; the actions taking none are left out. Each
// resumption begins where the action's window does and is not yet timed (its end = its start).
std::vector<LayerHandback> plan_handbacks(const ActorState& performance, int under, GroupSet groups,
                                          const TimeInterval& span);

// One action of a layer's stream as placed (layer_placement.cc), which place_handbacks amends.
struct HandbackStep {
  PerformedAction* action = nullptr;
  PlacedLayer* placed = nullptr;
};

// plan_handbacks' resumptions on the rough-cut in `s` (the layer placed, `below` the composite
// beneath it), each a level above the layer: from the layer as placed into `below`, then `below`,
// on the groups taken back, until the layer ends at span's end. The actions beneath yield
// `groups` over `span` but each group only until the resumption taking it back ends; the layer's
// actions let go of it where that resumption begins; the step playing then records it.
void place_handbacks(const ScriptLayer& layer, const CompositePtr& below, GroupSet groups,
                     const TimeInterval& span, double fps, DirectorState& s,
                     std::span<const HandbackStep> steps);

}  // namespace shaker::script
