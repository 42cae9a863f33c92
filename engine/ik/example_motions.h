// Hand-keyed motions of the canonical humanoid that the constraint engine's tests and benchmark
// start from (no motion models exist yet): the reach of thesis 7.3.1 and a long rough-cut of
// arm and torso sway for the clean-up benchmark.
#pragma once

#include <vector>

#include "clip/clip.h"
#include "ik/constraint_engine.h"

namespace shaker::ik {

// A right-hand reach forward: at rest until kReachStart, the palm at its goal at kReachGoal,
// settled at kReachSettle, held until kReachEnd.
inline constexpr double kReachStart = 0.5, kReachGoal = 1.5, kReachSettle = 2.0, kReachEnd = 3.0;
ClipPtr example_reach(const CharacterModel& humanoid);

// `seconds` of both arms and the torso swaying (keys every half second), feet flat at rest:
// seconds · fps frames, so its interval is [0, seconds − 1/fps].
ClipPtr example_sway(const CharacterModel& humanoid, double seconds, double fps = 30.0);

// The clean-up benchmark's scene: example_sway for `seconds`, both feet planted where they
// stand at rest (ball position and Foot orientation, priority 0, the whole time), and a
// right-palm goal near the swaying hand switching every second (priority 1).
struct ExampleScene {
  ClipPtr rough_cut;
  std::vector<TimedConstraint> constraints;
};
ExampleScene example_planted_scene(const CharacterModel& humanoid, double seconds,
                                   double fps = 30.0);

}  // namespace shaker::ik
