// Clip-hold: one instant of a clip stretched over an interval (the held pose of thesis 6.3; a
// time-warp can only stretch a frame between keys, this holds it on its own).
#pragma once

#include "clip/clip.h"

namespace shaker {

class ClipHold final : public Clip {
 public:
  // Throws shaker::Error for a null operand, a non-finite instant or interval, or an interval
  // whose end precedes its start.
  ClipHold(ClipPtr clip, double instant, TimeInterval interval);

  TimeInterval interval() const override { return interval_; }
  GroupSet defined_groups(double, const BelowLevels* below = nullptr) const override {
    return clip_->defined_groups(instant_, below);
  }
  void evaluate(double, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override {
    clip_->evaluate(instant_, groups, out, below);
  }
  Quat rotation(int bodypart, double, const BelowLevels* below = nullptr) const override {
    return clip_->rotation(bodypart, instant_, below);
  }
  Vec3 translation(double, const BelowLevels* below = nullptr) const override {
    return clip_->translation(instant_, below);
  }

  double instant() const { return instant_; }

 private:
  ClipPtr clip_;
  double instant_;
  TimeInterval interval_;
};

ClipPtr make_hold(ClipPtr clip, double instant, TimeInterval interval);

}  // namespace shaker
