// A pinned foot's path, and the check the clean's changes to it are kept by: its ramped releases
// (io/nail_ramps.h) and its heel-pitch smoothing (io/heel_pitch.h) may not make the foot's heel
// or ball pop more around them, nor turn a joint too far.
#pragma once

#include <array>
#include <vector>

#include "clip/sampled_primitive.h"
#include "ik/position_constraints.h"
#include "io/legs.h"
#include "skeleton/character_model.h"

namespace shaker {

// Frames on each side of a changed stretch its pop ratio is measured over, and the ratio a
// change may reach wherever the frames before it popped less (1: a step no larger than both its
// neighbours).
inline constexpr int kFootPopWindow = 3;
inline constexpr double kSmoothPop = 1.0;
// A change that leaves its foot as it was pops as much as before, to rounding: such a tie, read
// as more, dropped 13_26's left ball ramp at frame 171 at 30 fps on one solve and kept it on
// another.
inline constexpr double kPopTie = 1e-9;

// The pinned foot, per frame: its handles' world positions ([0] heel, [1] ball) and the height
// of its sole's lowest point (foot and toes solids) above the floor.
struct FootPath {
  std::array<std::vector<Vec3>, 2> handle;
  std::vector<double> sole;
};

// Foot `foot`'s path over every frame of `f`, its handles at `points` ([0] heel, [1] ball).
FootPath foot_path(const CharacterModel& model, const SampledFrames& f, int foot,
                   const std::array<ik::ActorPoint, 2>& points);

// The pop ratios (quality/metrics.h, the definition every command reports) of the leg's heel
// ([0]) and ball ([1]) over frames [first, last] alone.
std::array<double, 2> foot_pops(const CharacterModel& model, const SampledFrames& frames,
                                const Leg& leg, int first, int last);

// Does either of the leg's handles pop more in `after` than in `before`, beyond kSmoothPop, over
// frames [first, last] widened by kFootPopWindow each side (within the motion)?
bool foot_pops_more(const CharacterModel& model, const SampledFrames& before,
                    const SampledFrames& after, const Leg& leg, int first, int last);

// The largest turn of any joint between two motions' poses at frame f.
double widest_turn(const CharacterModel& model, const SampledFrames& a, const SampledFrames& b,
                   int f);

}  // namespace shaker
