#include "clip/hold.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

ClipHold::ClipHold(ClipPtr clip, double instant, TimeInterval interval)
    : Clip(clip ? clip->model() : throw Error("hold: the operand clip is null")),
      clip_(std::move(clip)),
      instant_(instant),
      interval_(interval) {
  if (!std::isfinite(instant_)) throw Error("hold: the held instant must be finite");
  if (!std::isfinite(interval_.start) || !std::isfinite(interval_.end))
    throw Error("hold: the interval must be finite");
  if (interval_.end < interval_.start) throw Error("hold: the interval ends before it starts");
}

ClipPtr make_hold(ClipPtr clip, double instant, TimeInterval interval) {
  return std::make_shared<const ClipHold>(std::move(clip), instant, interval);
}

}  // namespace shaker
