// Clip-mix (thesis 4.3.3, A.9): two clips mixed with a constant weight per bodypart-group, in
// one of two explicit modes (the thesis encoded the second as weights 100..101):
//  - kBlend: each group is (1 - w) first + w second (slerp / lerp); a group only the first
//    defines comes from it, a group only the second defines comes from it when its w > 0;
//  - kDifferential: the first plus w times the second's change since a reference time:
//    rotations (d^w) * first with d = second(t) * second(t_ref)^-1, the root translation
//    first + w (second(t) - second(t_ref)) (layering e.g. a shiver onto any motion).
// Each operand may be read with its own below-levels (thesis A.8-A.9), otherwise the caller's.
#pragma once

#include <optional>
#include <vector>

#include "clip/clip.h"

namespace shaker {

enum class MixMode { kBlend, kDifferential };

struct MixOptions {
  MixMode mode = MixMode::kBlend;
  // kDifferential: the second clip's time whose pose is the zero of the difference; unset
  // means the start of the second clip's interval.
  std::optional<double> reference_time;
  std::optional<BelowLevels> below_first, below_second;
};

class ClipMix final : public Clip {
 public:
  // `weights` holds one weight in [0, 1] per group of the model. Throws shaker::Error for a null
  // operand, operands of different models, a wrong number of weights or one outside [0, 1], a
  // non-finite reference time, or (kDifferential) a group with weight > 0 that the second clip
  // does not define at the reference time.
  ClipMix(ClipPtr first, ClipPtr second, std::vector<double> weights, MixOptions options = {});

  TimeInterval interval() const override { return first_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override;
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;

  const std::vector<double>& weights() const { return weights_; }
  MixMode mode() const { return mode_; }

 private:
  const BelowLevels* below_first(const BelowLevels* below) const {
    return below_first_ ? &*below_first_ : below;
  }
  const BelowLevels* below_second(const BelowLevels* below) const {
    return below_second_ ? &*below_second_ : below;
  }

  ClipPtr first_, second_;
  std::vector<double> weights_;
  MixMode mode_;
  GroupSet weighted_ = 0;  // groups with weight > 0
  std::optional<BelowLevels> below_first_, below_second_;
  Pose reference_;  // kDifferential: the second clip at the reference time
};

ClipPtr make_mix(ClipPtr first, ClipPtr second, std::vector<double> weights,
                 MixOptions options = {});
// Every group at the same weight.
std::vector<double> uniform_weights(const CharacterModel& model, double w);

}  // namespace shaker
