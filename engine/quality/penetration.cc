// Penetration: the deepest any bodypart's solid reaches below the floor.
#include <algorithm>

#include "quality/measures.h"

namespace shaker::quality {

double penetration_mm(const MotionGeometry& g, double floor_height) {
  const CharacterModel& model = g.model();
  double depth = 0.0;
  for (int f = 0; f < g.frames(); ++f) {
    const std::span<const Transform> world = g.frame(f);
    for (int b = 0; b < model.bodypart_count(); ++b)
      depth = std::max(depth, floor_height - lowest_point(model.bodypart(b).shape, world[b]));
  }
  return 1000.0 * depth;
}

}  // namespace shaker::quality
