#include "clip/select.h"

#include "core/error.h"

namespace shaker {

ClipSelect::ClipSelect(ClipPtr clip, GroupSet selected)
    : Clip(clip ? clip->model() : throw Error("select: the operand clip is null")),
      clip_(std::move(clip)),
      selected_(selected) {
  if (selected_ == 0) throw Error("select: the group set is empty");
  if ((selected_ & ~model().all_groups()) != 0)
    throw Error("select: the group set names groups " + model().class_name() + " lacks");
}

void ClipSelect::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  require_groups(groups, selected_, t);
  clip_->evaluate(t, groups, out, below);
}

Quat ClipSelect::rotation(int bodypart, double t, const BelowLevels* below) const {
  require_groups(group_bit(model().bodypart(bodypart).group), selected_, t);
  return clip_->rotation(bodypart, t, below);
}

Vec3 ClipSelect::translation(double t, const BelowLevels* below) const {
  require_groups(group_bit(root_group(model())), selected_, t);
  return clip_->translation(t, below);
}

ClipPtr make_select(ClipPtr clip, GroupSet selected) {
  return std::make_shared<const ClipSelect>(std::move(clip), selected);
}

}  // namespace shaker
