// Clip-blend (thesis 4.3.3, A.10): two clips overlapped in time, blended from the first to the
// second over a region of their overlap by a Hermite weight curve (slerp per rotation, lerp of
// the root translation). Before the region the first plays, after it the second. Inside it, a
// group defined by both is blended and a group defined by only one operand comes from that one
// (thesis A.1, DefinedGroups); give a partial operand a clip-select partner to avoid the jump.
#pragma once

#include <limits>

#include "clip/clip.h"

namespace shaker {

struct BlendOptions {
  // The blend region; NaN means the operands' overlap (its start, its end).
  double start = std::numeric_limits<double>::quiet_NaN();
  double end = std::numeric_limits<double>::quiet_NaN();
  // Slopes of the weight curve at its ends, in units of the normalised region (0: ease in/out;
  // 1 and 1: linear). At most 3 each, which keeps the weight monotone within [0, 1].
  double start_slope = 0.0;
  double end_slope = 0.0;
};

class ClipBlend final : public Clip {
 public:
  // Throws shaker::Error for a null operand, operands of different character models, operands
  // that do not overlap in time, a region outside the overlap or ending before it starts, or
  // slopes outside [0, 3].
  ClipBlend(ClipPtr first, ClipPtr second, BlendOptions options = {});

  TimeInterval interval() const override { return interval_; }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override;
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;

  // Weight of the second operand at t (0 before the region, 1 after it).
  double weight(double t) const;
  TimeInterval region() const { return {start_, end_}; }

 private:
  ClipPtr first_, second_;
  // Both operands rigid views of one clip (Clip::rigid_view; thesis figure 5-3 layers 7-8,
  // pivots stepping into a new direction): evaluated once, only the root curves differ.
  const Clip* shared_operand_ = nullptr;
  RootTransform transform_a_, transform_b_;
  double start_, end_, m0_, m1_;
  TimeInterval interval_;
};

ClipPtr make_blend(ClipPtr first, ClipPtr second, BlendOptions options = {});

}  // namespace shaker
