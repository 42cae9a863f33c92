// Hand-keyed motions of the canonical humanoid that the constraint engine's tests and benchmark
// start from (no motion models exist yet): the reach of thesis 7.3.1 and a long rough-cut of
// arm and torso sway for the clean-up benchmark.
#pragma once

#include "clip/clip.h"

namespace shaker::ik {

// A right-hand reach forward: at rest until kReachStart, the palm at its goal at kReachGoal,
// settled at kReachSettle, held until kReachEnd.
inline constexpr double kReachStart = 0.5, kReachGoal = 1.5, kReachSettle = 2.0, kReachEnd = 3.0;
ClipPtr example_reach(const CharacterModel& humanoid);

// `seconds` of both arms and the torso swaying (keys every half second), feet flat at rest.
ClipPtr example_sway(const CharacterModel& humanoid, double seconds);

}  // namespace shaker::ik
