// Clip-frame-cache: its operand's poses sampled once at the frames start + f / fps inside the
// operand's interval, for a subtree that several passes evaluate at the same frame times (the
// walk's rough-cut: its toe rolls, its plants' warp keys and the constraint engine's frames).
// A time with the bits of a frame's, read without `below`, copies the sample; any other time
// falls through to the operand, so the cache equals its operand bit for bit everywhere.
#pragma once

#include <optional>
#include <vector>

#include "clip/clip.h"

namespace shaker {

class ClipFrameCache final : public Clip {
 public:
  // Throws shaker::Error for a null operand or a start or frame rate that is not finite (the
  // rate positive).
  ClipFrameCache(ClipPtr operand, double start, double fps);

  TimeInterval interval() const override { return operand_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override;
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  // The operand's own curves (its direct lookups may round differently from its evaluate).
  Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const override {
    return operand_->rotation(bodypart, t, below);
  }
  Vec3 translation(double t, const BelowLevels* below = nullptr) const override {
    return operand_->translation(t, below);
  }
  std::optional<RigidView> rigid_view() const override { return operand_->rigid_view(); }

  int frame_count() const { return int(times_.size()); }

 private:
  // The sample index of t, or -1 when t is not exactly one of the frames.
  int frame_of(double t, const BelowLevels* below) const;

  ClipPtr operand_;
  double start_, fps_;
  int first_ = 0;                 // frame index of times_[0]
  std::vector<double> times_;     // start + f / fps
  std::vector<GroupSet> groups_;  // the operand's defined groups there
  std::vector<Vec3> roots_;
  std::vector<Quat> rotations_;  // bodypart_count per frame, frame-major
};

// The cache over every frame of `operand`'s interval.
ClipPtr make_frame_cache(ClipPtr operand, double start, double fps);

}  // namespace shaker
