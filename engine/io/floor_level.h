// The floor of a capture, found from the source's own feet before retargeting. CMU's floor is
// often tilted against the file's Y axis (the stance feet of 07_01.bvh climb 6 cm over a 3.7 m
// walk), and each skeleton's ankle and toe joints stand at their own heights above it.
#pragma once

#include <array>
#include <vector>

#include "core/math.h"

namespace shaker {

struct SourceFloor {
  Quat level = identity_quat();  // applied to the source's world frame, levels its floor
  double tilt_degrees = 0.0;
  // Heights of the heel (ankle joint) and ball (toe joint) points when they rest on the floor,
  // per foot ([0] left, [1] right): a low percentile of each foot's own points after levelling
  // (07_01's left toe stands 1.2 cm higher in stance than its right); and their means.
  std::array<double, 2> heel_heights{}, ball_heights{};
  double heel_height = 0.0, ball_height = 0.0;
};

// heel[s][f] and ball[s][f] are the source's points of foot s (0 left, 1 right) in frame f, in
// metres. The floor's slope is fitted to the heels in the frames where they are slow (< 0.2 m/s
// horizontally), each foot at its own height, only along directions the points span over a
// metre and only within 6 degrees of level; levelled, each foot's heel and ball heights are a low
// percentile of its own points.
// The floor height of one point's trajectory once levelled: a low percentile of its heights.
double floor_height(const std::vector<Vec3>& points, const Quat& level);

SourceFloor fit_source_floor(const std::array<std::vector<Vec3>, 2>& heel,
                             const std::array<std::vector<Vec3>, 2>& ball, double fps);

}  // namespace shaker
