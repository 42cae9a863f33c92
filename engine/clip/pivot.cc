#include "clip/pivot.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

ClipPivot::ClipPivot(ClipPtr clip, const Vec3& pivot_point, const Quat& rotate,
                     const Vec3& final_pos)
    : Clip(clip ? clip->model() : throw Error("pivot: the operand clip is null")),
      clip_(std::move(clip)),
      pivot_(pivot_point),
      rotate_(rotate),
      final_(final_pos) {
  if (!is_finite(pivot_) || !is_finite(final_))
    throw Error("pivot: pivot point and final position must be finite");
  if (!is_finite(rotate_) || std::fabs(glm::length(rotate_) - 1.0) > 1e-6)
    throw Error("pivot: the rotation must be a unit quaternion");
  rotate_ = glm::normalize(rotate_);
}

void ClipPivot::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  clip_->evaluate(t, groups, out, below);
  if (has_group(groups, root_group(model()))) pivot_root(out);
}

Quat ClipPivot::rotation(int bodypart, double t, const BelowLevels* below) const {
  const Quat q = clip_->rotation(bodypart, t, below);
  return bodypart == 0 ? rotate_ * q : q;
}

Vec3 ClipPivot::translation(double t, const BelowLevels* below) const {
  return final_ + rotate_ * (clip_->translation(t, below) - pivot_);
}

ClipPtr make_pivot(ClipPtr clip, const Vec3& pivot_point, const Quat& rotate,
                   const Vec3& final_pos) {
  return std::make_shared<const ClipPivot>(std::move(clip), pivot_point, rotate, final_pos);
}

}  // namespace shaker
