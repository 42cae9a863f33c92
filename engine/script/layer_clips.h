// The pieces layers and holds share when they go on the rough-cut (layer_placement.cc,
// hold_placement.cc): the clip-transitions over a set of groups, the resumption's duration, and
// the yielding of the invariants beneath.
#pragma once

#include <cmath>

#include "script/director.h"

namespace shaker::script {

inline double frame_time(double t, double fps) { return std::round(t * fps) / fps; }

// A blend over `groups` from `from` into `to` over `i`, both playing on in real time.
ClipPtr transition_clip(ClipPtr from, ClipPtr to, const TimeInterval& i, GroupSet groups);

// The resumption's duration (thesis 6.2.3.3) from `layer` at t back into `below`: its end pose
// floats with it, so durations are sampled frame by frame, from half to twice `in_seconds` (at
// least kMinResumptionFrames), and the one closest to what the pose distance asks for is taken;
// an explicit duration in `methods` is taken as it is.
double resumption_seconds(const motion::TransitionMethods& methods, const Clip& layer,
                          const Clip& below, GroupSet groups, double t, double in_seconds,
                          double fps);

// The actions in `state` whose windows meet `span` let go of their invariants on `groups` over
// it (a layer or hold has taken them).
void yield_groups(DirectorState& state, GroupSet groups, const TimeInterval& span);

}  // namespace shaker::script
