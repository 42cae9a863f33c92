#include "clip/pause.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

ClipPause::ClipPause(ClipPtr clip, double instant, double seconds)
    : Clip(clip ? clip->model() : throw Error("pause: the operand clip is null")),
      clip_(std::move(clip)),
      instant_(instant),
      seconds_(seconds) {
  if (!std::isfinite(instant_)) throw Error("pause: the paused instant must be finite");
  if (!std::isfinite(seconds_) || !(seconds_ > 0.0))
    throw Error("pause: the duration must be finite and positive");
}

TimeInterval ClipPause::interval() const {
  TimeInterval i = clip_->interval();
  if (i.end >= instant_) i.end += seconds_;
  if (i.start > instant_) i.start += seconds_;
  return i;
}

double ClipPause::original_time(double t) const {
  if (t <= instant_) return t;
  if (t <= instant_ + seconds_) return instant_;
  return t - seconds_;
}

ClipPtr make_pause(ClipPtr clip, double instant, double seconds) {
  return std::make_shared<const ClipPause>(std::move(clip), instant, seconds);
}

}  // namespace shaker
