#include "clip/pivot.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

ClipPivot::ClipPivot(ClipPtr clip, const Vec3& pivot_point, const Quat& rotate,
                     const Vec3& final_pos)
    : Clip(clip ? clip->model() : throw Error("pivot: the operand clip is null")),
      clip_(std::move(clip)) {
  if (!is_finite(pivot_point) || !is_finite(final_pos))
    throw Error("pivot: pivot point and final position must be finite");
  if (!is_finite(rotate) || std::fabs(glm::length(rotate) - 1.0) > 1e-6)
    throw Error("pivot: the rotation must be a unit quaternion");
  transform_ = {pivot_point, glm::normalize(rotate), final_pos};
}

void ClipPivot::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  clip_->evaluate(t, groups, out, below);
  if (has_group(groups, root_group(model()))) transform_.apply(out);
}

Quat ClipPivot::rotation(int bodypart, double t, const BelowLevels* below) const {
  const Quat q = clip_->rotation(bodypart, t, below);
  return bodypart == 0 ? transform_.rotate * q : q;
}

Vec3 ClipPivot::translation(double t, const BelowLevels* below) const {
  return transform_.final_pos +
         transform_.rotate * (clip_->translation(t, below) - transform_.pivot_point);
}

ClipPtr make_pivot(ClipPtr clip, const Vec3& pivot_point, const Quat& rotate,
                   const Vec3& final_pos) {
  return std::make_shared<const ClipPivot>(std::move(clip), pivot_point, rotate, final_pos);
}

}  // namespace shaker
