// measure_motion: validation first, then each measure over the motion's forward kinematics.
#include "quality/metrics.h"

#include <algorithm>

#include "quality/measures.h"

namespace shaker::quality {

namespace {

void take_largest(std::optional<double>& worst, double error) {
  worst = worst ? std::max(*worst, error) : error;
}

}  // namespace

Metrics measure_motion(const MotionFrames& motion, std::span<const Plant> plants,
                       std::span<const Goal> goals, const MetricOptions& options) {
  validate_inputs(motion, plants, goals, options);
  const MotionGeometry g(motion);
  Metrics m;
  m.frames = g.frames();
  m.goals = goal_results(motion, g, goals);
  for (const GoalResult& r : m.goals)
    take_largest(r.kind == GoalKind::kPosition ? m.goal_error_mm : m.goal_error_deg, r.error);
  const PlantMeasures p = measure_plants(g, plants, options.floor_height);
  m.skate_mm = p.skate_mm;
  m.skate_p95_mm = p.skate_p95_mm;
  m.float_mm = p.float_mm;
  m.penetration_mm = penetration_mm(g, options.floor_height, plants);
  m.limit_violations = limit_violations(motion);
  m.pop = pop_site(g);
  m.pop_ratio = m.pop.pop_ratio;
  m.com_outside_frames = com_outside_frames(g, plants);
  m.jerk_p95 = jerk_p95(g, motion.fps);
  return m;
}

}  // namespace shaker::quality
