// A nail that follows a path, one target per frame: the clean's ramps (io/nail_ramps.h) and its
// floor lift's handles (io/floor_lift.h) hold their handles on such paths.
#pragma once

#include <vector>

#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"

namespace shaker {

// A nail of `point` active from t0 over targets.size() frames at fps, on each frame's target
// (the nearest frame's between them), moving `groups`, at the engine's `priority`.
ik::TimedConstraint path_nail(const ik::ActorPoint& point, std::vector<Vec3> targets, double t0,
                              double fps, GroupSet groups, int priority = 0);

}  // namespace shaker
