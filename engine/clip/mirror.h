// Clip-mirror (thesis 4.3.4, A.6): reflects a motion across the coordinate plane orthogonal to
// an axis (X, the actor's lateral axis, by default). Positions negate that component;
// quaternions negate the two other vector components; the curves of lateral counterparts are
// swapped (the model's mirror map), which completes the reflection of the motion (not of the
// skeleton, which is assumed laterally symmetric).
#pragma once

#include <array>

#include "clip/clip.h"

namespace shaker {

enum class MirrorAxis { kX = 0, kY = 1, kZ = 2 };

class ClipMirror final : public Clip {
 public:
  // Throws shaker::Error for a null operand, or a model whose mirror map sends some group's
  // bodyparts into more than one group.
  explicit ClipMirror(ClipPtr clip, MirrorAxis axis = MirrorAxis::kX);

  TimeInterval interval() const override { return clip_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override;
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const override;
  Vec3 translation(double t, const BelowLevels* below = nullptr) const override;

  MirrorAxis axis() const { return axis_; }
  // The counterpart group set.
  GroupSet mirror_groups(GroupSet groups) const;

 private:
  Quat reflect(const Quat& q) const;
  Vec3 reflect(const Vec3& p) const;

  ClipPtr clip_;
  MirrorAxis axis_;
  std::array<int, kMaxGroups> group_mirror_{};
};

ClipPtr make_mirror(ClipPtr clip, MirrorAxis axis = MirrorAxis::kX);

}  // namespace shaker
