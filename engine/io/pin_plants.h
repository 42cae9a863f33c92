// `shaker import-bvh --clean`: the detected foot plants pinned through the constraint engine
// (thesis 7.3.2), so the retargeted feet do not skate. Inside each plant, each handle (heel,
// ball) is nailed only over its own contact frames (io/footsteps.h point_contacts: heel from
// heel-strike until it leaves the floor, ball from toe-strike until lift-off), each stretch of
// the plant where the foot touches at its own place (the stretch's flattest frame); the engine
// space-warps the motion into the nails where they switch on and off and solves every nailed
// frame with minimal deviation from the warped motion.
#pragma once

#include <array>
#include <vector>

#include "io/floor_lift.h"
#include "io/footsteps.h"
#include "io/nail_ramps.h"
#include "io/pop_repair.h"

namespace shaker {

// How one foot ([0] left, [1] right) was pinned.
struct FootPinning {
  int plants = 0;  // its plants
  int nailed = 0;  // those with at least one nail (a heel or ball touching for two frames)
  std::vector<NailRun> runs;      // its nails
  int ramps = 0;                  // releases of its nails eased (with an earlier pass)
  int dropped_ramps = 0;          // ramps the leg could not follow, left out
  int earlier_ramps = 0;          // releases of the earlier pass's nails eased
  int earlier_dropped_ramps = 0;  // and left out
  // A foot is "not planted" when it has no nailed plant: it never stood still on the floor (or
  // hovered over it) where the motion says it stood.
  bool planted() const { return nailed > 0; }
};

struct PinnedPlants {
  SampledFrames frames;  // the final-cut, as many frames as the input at the same rate
  int nails = 0;         // one per run of contact frames of a handle inside a plant
  int held = 0;          // the earlier pass's nails held again through this one's (kept, per run)
  std::array<FootPinning, 2> feet;
  int warp_keys = 0;
  int constrained_frames = 0;        // frames solved by IK
  std::vector<int> unsolved_frames;  // frames where some nail was not met (the solver's tolerance)
  double max_residual = 0.0;         // metres, worst nail row over every solved frame
};

// With `earlier` (the pass that gave `frames`), each foot's releases, and the earlier pass's that
// this one leaves free, are ramped (io/nail_ramps.h) once that foot is pinned; counted in feet[].
// Requires "L_Foot.heel", "L_Foot.ball" (and R_) handles on the feet of `model`, frames that
// define every group, and plants within the frames. threads as ConstraintEngineOptions (0:
// every hardware thread); the result is the same for any thread count. Without plants, or with
// a single frame, the frames come back unchanged.
PinnedPlants pin_plants(const CharacterModel& model, const SampledFrames& frames,
                        const std::vector<FootPlant>& plants, int threads = 1,
                        const PinnedPlants* earlier = nullptr);

// `import-bvh --clean`: pin_plants on the motion's plants, then once more on the plants the
// result's own feet show (detect_footsteps on it) and their own contacts: a foot the first pass
// left resting on the floor without a nail (13_26 at 30 fps: 762 frame pairs, 326 mm of travel)
// is pinned as well, so that the result does not skate on its own contacts (io/import_quality.h).
// The second pass ramps its releases and the first's that it leaves free (`earlier`). Then every
// solid is lifted out of the floor (io/floor_lift.h), and last the pops the clean made are eased
// against the uncleaned `frames` (io/pop_repair.h).
struct CleanedPlants {
  PinnedPlants capture;               // the pass on the given plants (the capture's)
  PinnedPlants own;                   // the pass on the result's own
  std::vector<FootPlant> own_plants;  // the plants of the second pass
  FloorLift floor;                    // own.frames lifted out of the floor
  PopRepair pops;                     // floor.frames with the clean's pops eased: the result
  const SampledFrames& frames() const { return pops.frames; }
};
CleanedPlants clean_plants(const CharacterModel& model, const SampledFrames& frames,
                           const std::vector<FootPlant>& plants, int threads = 1);

}  // namespace shaker
