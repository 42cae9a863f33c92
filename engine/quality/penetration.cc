// Penetration: the deepest any bodypart's solid reaches below the floor, or a planted
// bodypart's below the raised surface it stands on.
#include <algorithm>

#include "quality/measures.h"

namespace shaker::quality {

double penetration_mm(const MotionGeometry& g, double floor_height, std::span<const Plant> plants) {
  const CharacterModel& model = g.model();
  double depth = 0.0;
  for (int f = 0; f < g.frames(); ++f) {
    const std::span<const Transform> world = g.frame(f);
    for (int b = 0; b < model.bodypart_count(); ++b)
      depth = std::max(depth, floor_height - lowest_point(model.bodypart(b).shape, world[b]));
  }
  for (const Plant& p : plants) {
    if (p.surface == 0.0) continue;
    const int b = model.handle(p.handle).bodypart;
    for (int f = p.first_frame; f <= p.last_frame; ++f) {
      const double top = floor_height + p.surface;
      depth = std::max(depth, top - lowest_point(model.bodypart(b).shape, g.frame(f)[b]));
    }
  }
  return 1000.0 * depth;
}

}  // namespace shaker::quality
