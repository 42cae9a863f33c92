// The measures behind measure_motion (metrics.h), one file each, over the motion's forward
// kinematics computed once. Internal to the quality module: inputs arrive validated.
#pragma once

#include <span>
#include <vector>

#include "quality/metrics.h"

namespace shaker::quality {

// World transforms of every bodypart at every frame, frame-major.
class MotionGeometry {
 public:
  explicit MotionGeometry(const MotionFrames& motion);

  const CharacterModel& model() const { return *model_; }
  int frames() const { return frames_; }
  std::span<const Transform> frame(int f) const {
    return {world_.data() + size_t(f) * bodyparts_, size_t(bodyparts_)};
  }
  Vec3 handle_position(int f, const Handle& h) const { return frame(f)[h.bodypart].apply(h.point); }

 private:
  const CharacterModel* model_;
  int frames_ = 0, bodyparts_ = 0;
  std::vector<Transform> world_;
};

// Throws the errors metrics.h lists for measure_motion, the first one found.
void validate_inputs(const MotionFrames& motion, std::span<const Plant> plants,
                     std::span<const Goal> goals, const MetricOptions& options);

// The frame nearest `time` (which validation keeps inside the motion).
int nearest_frame(const MotionFrames& motion, double time);

// Per frame, is the handle in a plant? (plants of one handle do not overlap)
std::vector<char> planted_mask(std::span<const Plant> plants, const std::string& handle,
                               int frames);

struct PlantMeasures {
  double skate_mm = 0.0, skate_p95_mm = 0.0, float_mm = 0.0;
};
PlantMeasures measure_plants(const MotionGeometry& g, std::span<const Plant> plants,
                             double floor_height);

double penetration_mm(const MotionGeometry& g, double floor_height, std::span<const Plant> plants);

int limit_violations(const MotionFrames& motion);

std::vector<GoalResult> goal_results(const MotionFrames& motion, const MotionGeometry& g,
                                     std::span<const Goal> goals);

HandlePop pop_site(const MotionGeometry& g);

int com_outside_frames(const MotionGeometry& g, std::span<const Plant> plants);

// The 95th percentile of every handle's jerk magnitude at kJerkFps (m/s^3); 0 for a motion
// shorter than four samples.
double jerk_p95(const MotionGeometry& g, double fps);

}  // namespace shaker::quality
