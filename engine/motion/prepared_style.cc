#include "motion/prepared_style.h"

#include "clip/pivot.h"
#include "core/error.h"
#include "motion/actor_frame.h"
#include "style/base_motion_clip.h"
#include "style/canonical_time.h"

namespace shaker::motion {

ClipPtr align_base_motion(const ClipPtr& clip, double time) {
  Pose p;
  clip->pose(time, p);
  const ActorFrame f = frame_of_pose(p);
  return make_pivot(clip, f.origin, axis_angle({0.0, 1.0, 0.0}, -f.facing), Vec3(0.0));
}

PreparedStyle::PreparedStyle(Style style, const CharacterModel& model, std::string path,
                             const MotionModelRequirements& requirements,
                             const std::string& align_key_time)
    : style_(std::move(style)), model_(&model), path_(std::move(path)) {
  const std::vector<Error> errors = validate_style(style_, model, &requirements);
  if (!errors.empty()) {
    throw Error(path_ + ": " + errors.front().what());
  }
  for (const BaseMotion& b : style_.base_motions) {
    PreparedBaseMotion p;
    p.source = &b;
    p.align_time = key_time_seconds(b, align_key_time);
    p.clip = align_base_motion(base_motion_clip(b, model), p.align_time);
    base_motions_.push_back(std::move(p));
  }
}

const ParameterDefault* PreparedStyle::find_default(std::string_view name) const {
  for (const ParameterDefault& d : style_.defaults) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

}  // namespace shaker::motion
