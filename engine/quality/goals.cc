// Goal errors at the goals' frames: millimetres for positions, degrees for directions.
#include <cmath>

#include "core/error.h"
#include "quality/measures.h"

namespace shaker::quality {

int nearest_frame(const MotionFrames& motion, double time) {
  return int(std::round((time - motion.start) * motion.fps));
}

namespace {

// The angle between two non-zero vectors, accurate near 0 and pi (atan2, not acos).
double angle(const Vec3& a, const Vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

GoalResult goal_result(const MotionFrames& motion, const MotionGeometry& g, const Goal& goal) {
  const Handle& h = g.model().handle(goal.handle);
  GoalResult r{goal.name, goal.kind, goal.handle, nearest_frame(motion, goal.time)};
  const Transform& world = g.frame(r.frame)[h.bodypart];
  const Vec3 at = world.apply(h.point);
  if (goal.kind == GoalKind::kPosition) {
    const double error = glm::length(at - goal.target);
    r.met = error <= goal.tolerance;
    r.error = 1000.0 * error;
    r.tolerance = 1000.0 * goal.tolerance;
    return r;
  }
  const Vec3 wanted = goal.target - at;
  if (!(glm::length(wanted) > kMinGoalDistance))
    throw Error("quality: goal '" + goal.name + "': the target is at the handle " + goal.handle +
                " at frame " + std::to_string(r.frame) +
                " (within 1 nm), so there is no direction to point");
  const double error = angle(world.rotation * goal.axis, wanted);
  r.met = error <= goal.tolerance;
  r.error = kRadToDeg * error;
  r.tolerance = kRadToDeg * goal.tolerance;
  return r;
}

}  // namespace

std::vector<GoalResult> goal_results(const MotionFrames& motion, const MotionGeometry& g,
                                     std::span<const Goal> goals) {
  std::vector<GoalResult> out;
  for (const Goal& goal : goals) out.push_back(goal_result(motion, g, goal));
  return out;
}

}  // namespace shaker::quality
