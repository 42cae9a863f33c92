// Clip-repeater: a cyclic motion stitched to itself (thesis 5.2's repetitive motions: overlap
// the repetitions slightly and clip-blend them). Cycle k plays the operand shifted by k periods
// (period = duration - overlap); over each overlap the outgoing cycle eases into the incoming
// one. Each cycle's root advances by the cycle's horizontal (x, z) root displacement over one
// period, measured at mid-overlap, so a walk cycle walks on; the vertical stays as recorded and
// the root orientation is not turned (a turning cycle is not continued around the turn).
#pragma once

#include <limits>

#include "clip/clip.h"

namespace shaker {

struct RepeaterOptions {
  int cycles = 0;                                           // number of repetitions, or
  double until = std::numeric_limits<double>::quiet_NaN();  // repeat until this time
  double overlap = 0.0;  // seconds each cycle overlaps the next, at most half a cycle
};

class ClipRepeater final : public Clip {
 public:
  // Exactly one of `cycles` (>= 1) and `until` (after the operand's start) must be given.
  // Throws shaker::Error for a null operand, an operand of zero duration, a negative or
  // non-finite overlap or one above half the cycle, or neither/both of cycles and until.
  ClipRepeater(ClipPtr cycle, RepeaterOptions options);

  TimeInterval interval() const override { return interval_; }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override;
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;

  int cycles() const { return cycles_; }
  double period() const { return period_; }
  const Vec3& advance() const { return advance_; }

 private:
  ClipPtr clip_;
  double start_, period_, overlap_;
  int cycles_;
  Vec3 advance_{0.0};
  TimeInterval interval_;
};

ClipPtr make_repeater(ClipPtr cycle, RepeaterOptions options);

}  // namespace shaker
