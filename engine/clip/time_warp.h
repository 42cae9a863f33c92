// Clip-time-warp (thesis 4.3.2.2, A.3): a monotone Hermite map from warped (final animation)
// time to the operand's original time. Catmull-Rom tangents are shrunk segment by segment until
// each cubic is monotone, so time never runs backwards; the inverse map is exact, by cubic root
// finding. Beyond the extreme keys the warp at the nearest extreme key applies: time runs at
// rate +-1 (the sign of the map) from that key.
#pragma once

#include <vector>

#include "clip/clip.h"

namespace shaker {

struct TimeWarpKey {
  double original = 0.0;  // time in the operand
  double warped = 0.0;    // the animation time that maps to it
};

class ClipTimeWarp final : public Clip {
 public:
  // Keys are sorted by warped time. Throws shaker::Error for a null operand, no keys,
  // non-finite times, two keys at one warped time, or original times that are neither strictly
  // increasing nor strictly decreasing in warped order.
  ClipTimeWarp(ClipPtr warped, std::vector<TimeWarpKey> keys);

  TimeInterval interval() const override { return interval_; }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override;
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const override;
  Vec3 translation(double t, const BelowLevels* below = nullptr) const override;

  // thesis OrigTimeFromWarped / WarpedTimeFromOrig; exact inverses of each other.
  double original_time(double warped_time) const;
  double warped_time_from_original(double original_time) const;
  // d original / d warped at a warped time (the local playback rate).
  double rate(double warped_time) const;

  const std::vector<TimeWarpKey>& keys() const { return keys_; }
  const std::vector<double>& tangents() const { return tangents_; }
  const Clip& operand() const { return *warped_; }

 private:
  ClipPtr warped_;
  std::vector<TimeWarpKey> keys_;
  std::vector<double> w_, o_;     // warped and original key times
  std::vector<double> tangents_;  // d original / d warped at each key
  double sign_ = 1.0;             // +1 increasing map, -1 decreasing
  TimeInterval interval_;
};

ClipPtr make_time_warp(ClipPtr warped, std::vector<TimeWarpKey> keys);
// A shift: the operand's time `original_start` plays at animation time `warped_start`.
ClipPtr make_time_shift(ClipPtr clip, double original_start, double warped_start);
// A uniform scale of the operand's interval onto [warped_start, warped_end] (resampling a
// clip to a new duration, thesis figure 5-3 layer 2/10 style).
ClipPtr make_time_scale(ClipPtr clip, double warped_start, double warped_end);

}  // namespace shaker
