// Clip-pivot (thesis 4.3.2.3, A.5): rotates a whole motion rigidly about a fixed point, then
// moves that point. Only the root's motion curves change:
//   rot'(t) = rotate * rot(t),   pos'(t) = final_pos + rotate (pos(t) - pivot_point).
#pragma once

#include "clip/clip.h"

namespace shaker {

class ClipPivot final : public Clip {
 public:
  // Throws shaker::Error for a null operand, non-finite points or a non-unit rotation.
  ClipPivot(ClipPtr clip, const Vec3& pivot_point, const Quat& rotate, const Vec3& final_pos);

  TimeInterval interval() const override { return clip_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override {
    return clip_->defined_groups(t, below);
  }
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const override;
  Vec3 translation(double t, const BelowLevels* below = nullptr) const override;

  std::optional<RigidView> rigid_view() const override {
    return RigidView{clip_.get(), transform_};
  }

  const Vec3& pivot_point() const { return transform_.pivot_point; }
  const Quat& rotate() const { return transform_.rotate; }
  const Vec3& final_pos() const { return transform_.final_pos; }
  const ClipPtr& operand() const { return clip_; }

 private:
  ClipPtr clip_;
  RootTransform transform_;
};

ClipPtr make_pivot(ClipPtr clip, const Vec3& pivot_point, const Quat& rotate,
                   const Vec3& final_pos);

}  // namespace shaker
