// The quality metrics of an actor's final-cut in the terms of its actions: "planted" means an
// active foot-plant invariant (thesis 5.1.5), and each goal an action declared is checked at
// its key-time. What `shaker act` (and later `shaker run`) reports.
#pragma once

#include <vector>

#include "quality/metrics.h"
#include "script/actor.h"

namespace shaker::quality {

struct ActorMeasureInputs {
  MotionFrames motion;  // the final-cut's frames
  std::vector<Plant> plants;
  std::vector<Goal> goals;
};

// Plants over the frames each plant invariant is active (a frame whose time lies in the
// interval); goals at their key-times, a goal on a point of the actor itself (the watch) read
// from the final-cut at the frame nearest its time.
ActorMeasureInputs actor_measure_inputs(const script::ActorModel& actor,
                                        const script::ActorState& state,
                                        const script::FinalCut& cut);

// The part of `in` over the frames whose times lie in `span`: plants cut to it, goals whose
// times fall in it (what a script's `act:` line measures of one action). Empty when no frame
// lies in the span.
ActorMeasureInputs slice_measure_inputs(const ActorMeasureInputs& in, const TimeInterval& span);

Metrics measure_actor(const script::ActorModel& actor, const script::ActorState& state,
                      const script::FinalCut& cut, const MetricOptions& options = {});

}  // namespace shaker::quality
