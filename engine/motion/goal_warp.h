// Deformation of a blended motion to its precise goals (thesis 5.2.2.2): at each goal time an IK
// pose — the blended pose changed as little as possible (minimal deviation, thesis 4.4.1) until
// the goals hold — becomes a space-warp key, with zero displacement at chosen times around it.
// The goal is met by construction at its key, and the motion around it keeps the character of
// the blend because the warp's displacement is smooth.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "clip/clip.h"
#include "ik/solver.h"
#include "motion/invariant.h"

namespace shaker::motion {

struct GoalKey {
  double time = 0.0;                           // animation time
  std::vector<ik::ConstraintPtr> constraints;  // goals, and (priority 0) what must not move
};

struct GoalWarp {
  ClipPtr clip;
  std::vector<double> residuals;  // per key: the largest constraint residual after IK
  bool solved = true;             // every key's constraints met within the solver's tolerance
};

// Throws shaker::Error for a null motion, a key or zero time outside the motion's interval, two
// keys (or a key and a zero) at one time, or constraints the solver rejects.
GoalWarp warp_to_goals(const ClipPtr& motion, std::span<const GoalKey> keys,
                       std::span<const double> zero_times, GroupSet groups, double fps = 30.0,
                       const ik::SolverOptions& solver = {});

// Priority-0 nails holding each named handle where it is in `pose` (feet that must not slide
// while the goal is reached).
std::vector<ik::ConstraintPtr> hold_handles(const CharacterModel& model, const Pose& pose,
                                            std::span<const std::string_view> handles);

// Priority-0 nails holding each foot plant among `invariants` that is active at canonical time
// `canonical` on its point: keyed so, a goal is met with the feet where the actor really
// stands (the stance analyser's plants), and the clean-up has nothing to move at the key.
std::vector<ik::ConstraintPtr> plant_nails(std::span<const ActionInvariant> invariants,
                                           double canonical);

}  // namespace shaker::motion
