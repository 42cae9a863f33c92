// The constraint satisfaction engine of thesis 7.3.2: from an actor's rough-cut clip, its
// constraints with activation intervals and the bracketing key times its motion models export
// (thesis 3.5 step 2d), the final-cut clip-primitive that is as close to the rough-cut as
// possible while every constraint holds at every frame it is active, without the single-frame
// leaps per-frame IK alone gives where a constraint switches on (7.3.1).
//
// 1. A space-warp goes over the rough-cut. At every bracketing key frame and every frame where
//    a constraint activates or deactivates, IK (minimal deviation from the rough-cut pose) gives
//    a pose that becomes a warp key on the groups between each constrained bodypart and the
//    root, on those of every other persistent constraint then active, and on the bracketing
//    key's own groups. These key solves are independent of each other.
// 2. Per-frame IK on the space-warped clip, minimal deviation from the warped pose, for every
//    frame with an active constraint (the others take the warped pose, clamped to the limits),
//    recorded into the final-cut. Frames are solved on `threads` threads, each frame by exactly
//    the same computation as single-threaded, so the result is bit-identical.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "clip/sampled_primitive.h"
#include "ik/solver.h"

namespace shaker::ik {

// A constraint of actor 0 with the interval over which it is active (start == end: an
// instantaneous constraint, active at the one frame nearest that time) and the bodypart-groups
// its effect must be keyed on: those between each constrained bodypart and the root
// (chain_groups).
struct TimedConstraint {
  ConstraintPtr constraint;
  TimeInterval active;
  GroupSet groups = kNoGroups;
};

// A motion model's key time with the groups it may touch (thesis 3.5 step 2d).
struct BracketKey {
  double time = 0.0;
  GroupSet groups = kNoGroups;
};

// The groups of every bodypart from `bodypart` up to the root.
GroupSet chain_groups(const CharacterModel& model, int bodypart);

struct ConstraintEngineOptions {
  double fps = 30.0;  // frame rate of the final-cut, frame 0 at the rough-cut's start
  int threads = 1;    // per-frame solves in parallel; 0: every hardware thread
  SolverOptions solver;
  // The warp leaves the first frame with no displacement velocity (a re-synthesis continuing a
  // frozen motion there): each group's first key after it takes G1 tangents, so that the
  // first key keeps its held (zero) outside tangent.
  bool ease_from_start = false;
  // Constraints that share no group are solved one part after another, each over its own groups
  // (constraint_parts.h): a layered action's hand then leaves the root that the feet beneath
  // hang from, and a key at a switch keys only the constraints sharing groups with it. Off, every
  // frame's and key's active constraints are one solve (the importer's clean-up).
  bool split_parts = false;
};

struct ConstraintEngineResult {
  std::shared_ptr<const SampledPrimitive> final_cut;
  std::shared_ptr<const Clip> warped;  // the space-warped rough-cut
  int warp_keys = 0;                   // key frames (bracketing and (de)activation)
  int constrained_frames = 0;          // frames with an active constraint, each solved by IK
  std::vector<int> unsolved_frames;    // frames where some active constraint was not met
  double max_residual = 0.0;           // worst constraint row over every solved frame
  long iterations = 0;                 // IK sub-problems over every solved frame
};

// Throws shaker::Error for a null rough-cut or constraint, a rough-cut that lacks a full
// complement of groups or is shorter than one frame, a non-positive frame rate, a negative
// thread count, an interval that is not finite, ends before it starts or misses every frame,
// a bracketing key outside the rough-cut, group sets naming groups the model lacks, and a
// constraint that refers to another actor or a missing bodypart or DOF.
ConstraintEngineResult run_constraint_engine(const ClipPtr& rough_cut,
                                             std::span<const TimedConstraint> constraints,
                                             std::span<const BracketKey> brackets,
                                             const ConstraintEngineOptions& options = {});

}  // namespace shaker::ik
