// Two actors against each other (a scene's "pairs"): how close their bodies come and how deep
// they interpenetrate. Each bodypart's solid is taken as the capsule along its longest axis with
// the mean of its two other half-extents as radius (a box or an ellipsoid's inscribed-ish
// capsule: a conservative-enough stand-in that costs one segment-segment distance a pair of
// bodyparts), with a bounding-sphere test first (the broad phase).
#pragma once

#include <span>
#include <vector>

#include "quality/metrics.h"

namespace shaker::quality {

struct PairMeasures {
  double min_distance_mm = 0.0;      // the least gap between any two bodyparts' solids (0 touching)
  double interpenetration_mm = 0.0;  // the deepest overlap (0 when they never overlap)
  int interpenetration_frames = 0;   // frames with an overlap over kPairContactMm
};

inline constexpr double kPairContactMm = 1.0;  // a touch, not an interpenetration

// Every pair of `motions`, (0,1), (0,2), ... (1,2), ...: each actor's solids computed once, its
// frames matched with the other's by time over the span both cover. Throws shaker::Error for
// motions of different rates or with no common frame.
std::vector<PairMeasures> measure_pairs(std::span<const MotionFrames> motions);

}  // namespace shaker::quality
