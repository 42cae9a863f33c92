#include "clip/frame_cache.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/error.h"

namespace shaker {

namespace {

const Clip& checked(const ClipPtr& operand) {
  if (!operand) throw Error("clip-frame-cache: null operand");
  return *operand;
}

}  // namespace

ClipFrameCache::ClipFrameCache(ClipPtr operand, double start, double fps)
    : Clip(checked(operand).model()), operand_(std::move(operand)), start_(start), fps_(fps) {
  if (!std::isfinite(start)) throw Error("clip-frame-cache: the start time must be finite");
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw Error("clip-frame-cache: the frame rate must be positive and finite");
  const TimeInterval span = operand_->interval();
  first_ = int(std::ceil((span.start - start_) * fps_));
  while (start_ + double(first_) / fps_ < span.start) ++first_;
  const int n = model().bodypart_count();
  Pose p;
  for (int f = first_; start_ + double(f) / fps_ <= span.end; ++f) {
    const double t = start_ + double(f) / fps_;
    const GroupSet g = operand_->defined_groups(t);
    operand_->evaluate(t, g, p);
    times_.push_back(t);
    groups_.push_back(g);
    roots_.push_back(p.root);
    rotations_.insert(rotations_.end(), p.rotations.begin(), p.rotations.begin() + n);
  }
}

int ClipFrameCache::frame_of(double t, const BelowLevels* below) const {
  if (below || !std::isfinite(t)) return -1;
  const double k = std::round((t - start_) * fps_) - first_;
  if (!(k >= 0.0 && k < double(times_.size()))) return -1;
  const int f = int(k);
  // Bitwise: -0 and +0 are different times to the operand.
  return std::bit_cast<uint64_t>(times_[f]) == std::bit_cast<uint64_t>(t) ? f : -1;
}

GroupSet ClipFrameCache::defined_groups(double t, const BelowLevels* below) const {
  const int f = frame_of(t, below);
  return f < 0 ? operand_->defined_groups(t, below) : groups_[f];
}

void ClipFrameCache::evaluate(double t, GroupSet groups, Pose& out,
                              const BelowLevels* below) const {
  const int f = frame_of(t, below);
  if (f < 0) {
    operand_->evaluate(t, groups, out, below);
    return;
  }
  require_groups(groups, groups_[f], t);
  const CharacterModel& m = model();
  const Quat* q = rotations_.data() + size_t(f) * m.bodypart_count();
  for (int g = 0; g < m.group_count(); ++g) {
    if (!has_group(groups, g)) continue;
    for (int p : m.group_members(g)) out.rotations[p] = q[p];
  }
  if (has_group(groups, root_group(m))) out.root = roots_[f];
}

ClipPtr make_frame_cache(ClipPtr operand, double start, double fps) {
  return std::make_shared<ClipFrameCache>(std::move(operand), start, fps);
}

}  // namespace shaker
