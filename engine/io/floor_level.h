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
  // Heights of the heel (ankle joint) and ball (toe joint) points when they rest on the floor:
  // a low percentile of both feet's points after levelling.
  double heel_height = 0.0, ball_height = 0.0;
};

// heel[s][f] and ball[s][f] are the source's points of foot s (0 left, 1 right) in frame f, in
// metres. A plane y = a + b x + z c is fitted to the heels in the frames where they are slow
// (< 0.2 m/s horizontally; least squares, twice, the second time without the points more than
// 2 cm off the first plane; only when those spread over a metre, and only planes within 6
// degrees of level).
SourceFloor fit_source_floor(const std::array<std::vector<Vec3>, 2>& heel,
                             const std::array<std::vector<Vec3>, 2>& ball, double fps);

}  // namespace shaker
