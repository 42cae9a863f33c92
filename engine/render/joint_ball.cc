#include "render/joint_ball.h"

#include <algorithm>

namespace shaker::render {

namespace {
constexpr double kShare = 0.4;  // of the thinnest meeting ellipsoid's smallest extent
}

double joint_ball_radius(const CharacterModel& model, int child) {
  const int parent = model.bodypart(child).parent;
  if (parent < 0) return 0.0;
  double thinnest = 1e300;
  for (int b : {child, parent}) {
    const Shape& s = model.bodypart(b).shape;
    if (s.kind != ShapeKind::kEllipsoid) continue;
    thinnest = std::min({thinnest, s.extent.x, s.extent.y, s.extent.z});
  }
  return thinnest < 1e300 ? kShare * thinnest : 0.0;
}

}  // namespace shaker::render
