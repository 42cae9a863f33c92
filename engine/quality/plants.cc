// Foot skate and floating plants: how far planted handles travel and rise while planted.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/statistics.h"
#include "quality/measures.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::quality {

namespace {

// The handle's height above the floor when the model stands at rest on it: its rest-pose height
// above the lowest point of any solid at rest (20 mm for the humanoid's heel and ball handles,
// whose soles are then on the floor).
double rest_height(const CharacterModel& model, const Handle& h) {
  Transform world[kMaxBodyparts];
  const int n = model.bodypart_count();
  world_transforms(model, model.rest_pose(), std::span<Transform>(world, n));
  double lowest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < n; ++b)
    lowest = std::min(lowest, lowest_point(model.bodypart(b).shape, world[b]));
  return world[h.bodypart].apply(h.point).y - lowest;
}

double horizontal_distance(const Vec3& a, const Vec3& b) {
  const double dx = a.x - b.x, dz = a.z - b.z;
  return std::sqrt(dx * dx + dz * dz);
}

}  // namespace

std::vector<char> planted_mask(std::span<const Plant> plants, const std::string& handle,
                               int frames) {
  std::vector<char> mask(frames, 0);
  for (const Plant& p : plants) {
    if (p.handle != handle) continue;
    std::fill(mask.begin() + p.first_frame, mask.begin() + p.last_frame + 1, 1);
  }
  return mask;
}

PlantMeasures measure_plants(const MotionGeometry& g, std::span<const Plant> plants,
                             double floor_height) {
  std::vector<double> steps;  // metres, one per planted frame whose previous frame is planted too
  double rise = 0.0;
  for (const Plant& p : plants) {
    const Handle& h = g.model().handle(p.handle);
    const double rest = rest_height(g.model(), h);
    for (int f = p.first_frame; f <= p.last_frame; ++f) {
      const Vec3 at = g.handle_position(f, h);
      rise = std::max(rise, at.y - floor_height - p.surface - rest);
      if (f > p.first_frame) steps.push_back(horizontal_distance(at, g.handle_position(f - 1, h)));
    }
  }
  PlantMeasures out;
  out.float_mm = 1000.0 * rise;
  if (steps.empty()) return out;
  double sum = 0.0;
  for (double s : steps) sum += s;
  out.skate_mm = 1000.0 * sum / double(steps.size());
  out.skate_p95_mm = 1000.0 * percentile(std::move(steps), 0.95);
  return out;
}

}  // namespace shaker::quality
