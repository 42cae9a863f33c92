#include "clip/repeater.h"

#include <algorithm>
#include <cmath>

#include "clip/pose_blend.h"
#include "core/error.h"

namespace shaker {

ClipRepeater::ClipRepeater(ClipPtr cycle, RepeaterOptions o)
    : Clip(cycle ? cycle->model() : throw Error("repeater: the operand clip is null")),
      clip_(std::move(cycle)) {
  const TimeInterval iv = clip_->interval();
  const double d = iv.duration();
  if (!(d > 0.0)) throw Error("repeater: the cycle has zero duration");
  if (!std::isfinite(o.overlap) || o.overlap < 0.0 || o.overlap > 0.5 * d)
    throw Error("repeater: the overlap must lie in [0, " + std::to_string(0.5 * d) +
                "] s (half the cycle), found " + std::to_string(o.overlap));
  const bool by_count = o.cycles != 0, by_time = !std::isnan(o.until);
  if (by_count == by_time) throw Error("repeater: give either a cycle count or an end time");
  start_ = iv.start;
  overlap_ = o.overlap;
  period_ = d - o.overlap;
  if (by_count) {
    if (o.cycles < 1) throw Error("repeater: the cycle count must be at least 1");
    cycles_ = o.cycles;
    interval_ = {start_, start_ + (cycles_ - 1) * period_ + d};
  } else {
    if (!std::isfinite(o.until) || !(o.until > start_))
      throw Error("repeater: the end time must be finite and after the cycle's start");
    cycles_ = std::max(1, int(std::ceil((o.until - start_ - d) / period_ - 1e-12)) + 1);
    interval_ = {start_, o.until};
  }
  if (has_group(clip_->defined_groups(start_), root_group(model()))) {
    const double mid = start_ + 0.5 * overlap_;
    advance_ = clip_->translation(mid + period_) - clip_->translation(mid);
    advance_.y = 0.0;
  }
}

GroupSet ClipRepeater::defined_groups(double t, const BelowLevels* below) const {
  const double u = std::clamp(t, interval_.start, interval_.end) - start_;
  const int k = std::clamp(int(std::floor(u / period_)), 0, cycles_ - 1);
  return clip_->defined_groups(start_ + u - k * period_, below);
}

void ClipRepeater::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  const double u = std::clamp(t, interval_.start, interval_.end) - start_;
  const int k = std::clamp(int(std::floor(u / period_)), 0, cycles_ - 1);
  const double tau = u - k * period_;  // time into cycle k
  const bool root = has_group(groups, root_group(model()));
  clip_->evaluate(start_ + tau, groups, out, below);
  if (root) out.root += advance_ * double(k);
  if (k == 0 || tau >= overlap_) return;
  // Overlap with the previous cycle, which is still playing its last `overlap_` seconds.
  Pose prev;
  clip_->evaluate(start_ + tau + period_, groups, prev, below);
  if (root) prev.root += advance_ * double(k - 1);
  blend_poses(model(), groups, prev, out, blend_weight(tau / overlap_), out);
}

ClipPtr make_repeater(ClipPtr cycle, RepeaterOptions options) {
  return std::make_shared<const ClipRepeater>(std::move(cycle), options);
}

}  // namespace shaker
