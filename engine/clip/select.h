// Clip-select (thesis 4.3.5, A.7): only the chosen bodypart-groups of a clip; reading any other
// group is an error. Used to give a clip-blend operands with matching groups.
#pragma once

#include "clip/clip.h"

namespace shaker {

class ClipSelect final : public Clip {
 public:
  // Throws shaker::Error for a null operand, or an empty group set or one naming groups the
  // model lacks.
  ClipSelect(ClipPtr clip, GroupSet selected);

  TimeInterval interval() const override { return clip_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override {
    return clip_->defined_groups(t, below) & selected_;
  }
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const override;
  Vec3 translation(double t, const BelowLevels* below = nullptr) const override;

  GroupSet selected() const { return selected_; }

 private:
  ClipPtr clip_;
  GroupSet selected_;
};

ClipPtr make_select(ClipPtr clip, GroupSet selected);

}  // namespace shaker
