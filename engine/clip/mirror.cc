#include "clip/mirror.h"

#include "core/error.h"

namespace shaker {

ClipMirror::ClipMirror(ClipPtr clip, MirrorAxis axis)
    : Clip(clip ? clip->model() : throw Error("mirror: the operand clip is null")),
      clip_(std::move(clip)),
      axis_(axis) {
  const CharacterModel& m = model();
  if (int(axis) < 0 || int(axis) > 2) throw Error("mirror: the axis must be X, Y or Z");
  group_mirror_.fill(-1);
  for (int b = 0; b < m.bodypart_count(); ++b) {
    const int g = m.bodypart(b).group, mg = m.bodypart(m.bodypart(b).mirror).group;
    if (group_mirror_[g] != -1 && group_mirror_[g] != mg)
      throw Error("mirror: the mirror map of " + m.class_name() + " sends group " +
                  m.group_name(g) + " into more than one group");
    group_mirror_[g] = mg;
  }
}

GroupSet ClipMirror::mirror_groups(GroupSet groups) const {
  GroupSet r = 0;
  for (int g = 0; g < model().group_count(); ++g) {
    if (has_group(groups, g)) r |= group_bit(group_mirror_[g]);
  }
  return r;
}

Quat ClipMirror::reflect(const Quat& q) const {
  switch (axis_) {
    case MirrorAxis::kX:
      return Quat(q.w, q.x, -q.y, -q.z);
    case MirrorAxis::kY:
      return Quat(q.w, -q.x, q.y, -q.z);
    default:
      return Quat(q.w, -q.x, -q.y, q.z);
  }
}

Vec3 ClipMirror::reflect(const Vec3& p) const {
  Vec3 r = p;
  r[int(axis_)] = -r[int(axis_)];
  return r;
}

GroupSet ClipMirror::defined_groups(double t, const BelowLevels* below) const {
  return mirror_groups(clip_->defined_groups(t, below));
}

void ClipMirror::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  const CharacterModel& m = model();
  Pose src;
  clip_->evaluate(t, mirror_groups(groups), src, below);
  for (int b = 0; b < m.bodypart_count(); ++b) {
    if (has_group(groups, m.bodypart(b).group))
      out.rotations[b] = reflect(src.rotations[m.bodypart(b).mirror]);
  }
  if (has_group(groups, root_group(m))) out.root = reflect(src.root);
}

Quat ClipMirror::rotation(int bodypart, double t, const BelowLevels* below) const {
  return reflect(clip_->rotation(model().bodypart(bodypart).mirror, t, below));
}

Vec3 ClipMirror::translation(double t, const BelowLevels* below) const {
  return reflect(clip_->translation(t, below));
}

ClipPtr make_mirror(ClipPtr clip, MirrorAxis axis) {
  return std::make_shared<const ClipMirror>(std::move(clip), axis);
}

}  // namespace shaker
