// A nailed foot's speed eased in where a nail lets go (issue 17): a nail holds its handle still,
// and where it released the handle took the motion's speed in one frame (131_01's right heel
// 11.3 mm in one frame at 120 fps after steps under 0.01 mm). After the constraint engine has
// pinned a foot, each release gets a ramp a few frames long: the handle held on a target that
// leaves the pinned point with zero velocity and joins the pinned motion's own path with its
// velocity (a smoothstep in between), so position and speed are both continuous. Where the
// foot's other handle stays nailed, the ramp turns the foot about it (the heel rising while the
// ball holds), so that the two nails of one rigid foot agree. io/pin_plants.h ramps the second
// pass's releases and those of the first's nails that the second leaves free.
#pragma once

#include <limits>
#include <vector>

#include "clip/sampled_primitive.h"
#include "core/math.h"
#include "skeleton/character_model.h"

namespace shaker {

// One nail of a foot: its handle ([0] heel, [1] ball) held over frames [first, last], first <
// last. A nail whose release is not to be ramped (another pass eased it) still keeps ramps off
// its frames; a ramp of its release may take the sole at most `deepest` below the floor, and
// fits in the frames that the ramps of nails of a higher rank (a lower number) leave free.
struct NailRun {
  int handle = 0;
  int first = 0, last = 0;
  bool ramped = true;
  double deepest = std::numeric_limits<double>::infinity();
  int rank = 0;
  Vec3 target{0.0};  // where it holds its handle (io/pin_plants.h; unused by the ramps)
};

// What became of a nail's release.
enum class Release { kStep, kRamped, kDropped };

struct RampedNails {
  SampledFrames frames;          // the pinned frames with the ramps
  int ramps = 0;                 // releases ramped
  int dropped = 0;               // ramps the leg could not follow, left out
  std::vector<Release> release;  // per nail, in the order given
};

inline constexpr double kNailRamp = 0.15;      // seconds, the longest ramp
inline constexpr double kRampSink = 0.5e-3;    // metres a ramp may sink the foot below the pinned
inline constexpr double kRampToesSink = 2e-3;  // and the sole, whose toes are bent out after
inline constexpr double kMaxRampTurn = 10.0 * kDegToRad;  // the most a ramp turns a joint

// The releases of the nails `runs` of one foot (`foot`: 0 the left leg of io/legs.h, 1 the
// right) over `pinned` (the engine's final-cut, in which the nails hold), each ramp at most
// kNailRamp long and kept to frames where its handle is free and no other ramp lies, and, turning
// about the other handle, where that one is nailed (else where it is free), solved through the
// constraint engine moving `groups`. A ramp the leg cannot follow, one that turns a joint more
// than kMaxRampTurn from `pinned`, one around which the heel or the ball pops more (the quality
// module's pop ratio, over the ramp and a few frames each side) than around the release it eases,
// or one that puts the foot more than kRampSink (the sole, with its toes, kRampToesSink) deeper
// into the floor than `pinned` has it or the sole more than its nail's `deepest` below it, is
// left out (its frames back to `pinned`'s) and the rest checked again, until all that are left
// pass. A ramp turning about the other handle that the leg cannot follow is first fitted again,
// leaving the nail up to 0.3 s before its last frame and joining the path up to 0.15 s later,
// so that it is nowhere below the path after the release (the heel rising while the leg still
// reaches). Throws shaker::Error for a foot other than 0 or 1 and a run with another handle
// or outside the frames.
RampedNails ramp_releases(const CharacterModel& model, const SampledFrames& pinned, int foot,
                          const std::vector<NailRun>& runs, GroupSet groups, int threads = 1);

}  // namespace shaker
