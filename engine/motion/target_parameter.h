// A target parameter (thesis 5.1.2) read through the actor's world view: a point in the actor's
// frame, another actor's handle or a rigid body, as the world position it names at a time, and
// the finding for a target the world lacks. Shared by the models that aim or reach at targets.
#pragma once

#include <optional>

#include "motion/action.h"

namespace shaker::motion {

// The world position `t` names at `time`; nullopt when the actor, handle or body is unknown.
std::optional<Vec3> target_world(const TargetRef& t, const ActionInputs& in, double time);

// The error finding for an explicit setting whose actor handle or rigid body the world lacks
// (with the closest name), or nullopt when it resolves (points always do).
std::optional<Finding> missing_target(const ParameterSetting& setting, const ActionInputs& in);

}  // namespace shaker::motion
