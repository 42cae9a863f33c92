// A pause (thesis 6.3.1): the operand stopped at one instant for a while, the rest of it played
// that much later — a time-warp whose map is flat over [instant, instant + seconds]. (A
// clip-time-warp's map is strictly monotone, so the flat piece is a clip of its own.)
#pragma once

#include "clip/clip.h"

namespace shaker {

class ClipPause final : public Clip {
 public:
  // Throws shaker::Error for a null operand, a non-finite instant, or a duration that is not
  // finite and positive.
  ClipPause(ClipPtr clip, double instant, double seconds);
  TimeInterval interval() const override;
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override {
    return clip_->defined_groups(original_time(t), below);
  }
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override {
    clip_->evaluate(original_time(t), groups, out, below);
  }
  // The operand's time that plays at animation time t.
  double original_time(double t) const;

 private:
  ClipPtr clip_;
  double instant_, seconds_;
};

ClipPtr make_pause(ClipPtr clip, double instant, double seconds);

}  // namespace shaker
