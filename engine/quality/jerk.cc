// Jerk: the third derivative of every handle's position, at 30 fps whatever the motion's rate,
// so that a capture at 120 fps and its 30 fps synthesis are measured on the same footing (a
// finite difference amplifies noise by the cube of the rate).
#include <algorithm>
#include <cmath>

#include "core/statistics.h"
#include "quality/measures.h"

namespace shaker::quality {

namespace {

// The handle's position at time `t` seconds after the motion's first frame, linear between
// frames (exact at the motion's own frames when it runs at kJerkFps).
Vec3 position_at(const MotionGeometry& g, const Handle& h, double fps, double t) {
  const double at = t * fps;
  const int f = std::min(int(std::floor(at)), g.frames() - 1);
  const double w = at - f;
  const Vec3 a = g.handle_position(f, h);
  if (w <= 0.0 || f + 1 >= g.frames()) return a;
  return a + (g.handle_position(f + 1, h) - a) * w;
}

}  // namespace

double jerk_p95(const MotionGeometry& g, double fps) {
  const double duration = (g.frames() - 1) / fps;
  const int samples = int(std::floor(duration * kJerkFps + 1e-9)) + 1;
  if (samples < 4) return 0.0;
  const double cube = kJerkFps * kJerkFps * kJerkFps;
  std::vector<double> jerks;
  jerks.reserve(size_t(samples - 3) * g.model().handles().size());
  std::vector<Vec3> p(size_t(samples), Vec3{0.0});
  for (const Handle& h : g.model().handles()) {
    for (int k = 0; k < samples; ++k) p[k] = position_at(g, h, fps, k / kJerkFps);
    for (int k = 0; k + 3 < samples; ++k)
      jerks.push_back(glm::length(p[k + 3] - 3.0 * p[k + 2] + 3.0 * p[k + 1] - p[k]) * cube);
  }
  return percentile(std::move(jerks), 0.95);
}

}  // namespace shaker::quality
