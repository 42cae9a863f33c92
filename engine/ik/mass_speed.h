// Mass speed and mass-speed limits (thesis 6.1.3.4): how much of its own mass a bodypart-group
// moves per second (the own-muscles pose distance between nearby poses over the time between
// them), and an analyser that measures each group's limit from a set of fast motions.
#pragma once

#include <span>
#include <vector>

#include "clip/clip.h"

namespace shaker::ik {

// Per-group mass speed (kg·m/s) of `clip` over [t, t + dt]; out holds group_count() values.
void mass_speed(const Clip& clip, double t, double dt, std::span<double> out);

struct MassSpeedLimits {
  std::vector<double> limit;    // per group, kg·m/s: the fastest speed seen
  std::vector<double> at_time;  // when it was seen, in its motion
  std::vector<int> motion;      // which motion showed it
};

// Samples every motion at `fps` over its interval and takes, per group, the largest mass
// speed between consecutive samples. Throws shaker::Error for no motions, motions of different
// character models, a non-positive frame rate or a motion shorter than one frame.
MassSpeedLimits analyse_mass_speed_limits(std::span<const ClipPtr> motions, double fps = 30.0);

}  // namespace shaker::ik
