#include "motion/gesture.h"

#include <cmath>

#include "clip/composite.h"
#include "clip/hold.h"
#include "clip/mirror.h"
#include "clip/mix.h"
#include "clip/pivot.h"
#include "clip/transition.h"
#include "core/error.h"
#include "motion/base_motion_blend.h"

namespace shaker::motion {

std::vector<KeyTime> shifted_key_times(const BaseMotion& b, double start_time) {
  std::vector<KeyTime> out = b.key_times;
  const double shift = start_time - b.key_times.front().seconds;
  for (KeyTime& k : out) k.seconds += shift;
  return out;
}

ClipPtr place_in_frame(const ClipPtr& clip, const ActorFrame& frame) {
  if (frame.origin == Vec3(0.0) && frame.facing == 0.0) return clip;
  return make_pivot(clip, Vec3(0.0), frame.rotation(), frame.origin);
}

namespace {

// The motion outside the span `pieces` cover (each piece placed where its source lies, in order)
// and the pieces inside it, mixed over the motion at `weight`.
ClipPtr spliced(const ClipPtr& motion, std::vector<CompositeSegment> pieces, double weight) {
  const CharacterModel& m = motion->model();
  const TimeInterval i = motion->interval();
  const double from = pieces.front().source->start, to = pieces.back().source->end;
  std::vector<CompositeSegment> segments;
  if (from > i.start) segments.emplace_back(motion, m.all_groups(), 0, TimeInterval{i.start, from});
  for (CompositeSegment& p : pieces) segments.push_back(std::move(p));
  if (i.end > to) segments.emplace_back(motion, m.all_groups(), 0, TimeInterval{to, i.end});
  return make_mix(motion, make_composite(m, std::move(segments)), uniform_weights(m, weight));
}

}  // namespace

ClipPtr steadied_hold(const ClipPtr& motion, double from, double to, double weight) {
  if (!(weight > 0.0) || !(to > from)) return motion;
  const CharacterModel& m = motion->model();
  // The steady version: the motion itself outside [from, to], and inside a Hermite from its pose
  // and velocity at `from` to those at `to` (C1 at both ends, none of the texture in between).
  TransitionSpec bridge;
  bridge.from = motion;
  bridge.to = motion;
  bridge.interval = {from, to};
  bridge.groups = m.all_groups();
  bridge.shapes.fill(TransitionShape::kPoseToPose);
  std::vector<CompositeSegment> steady;
  steady.emplace_back(make_transition(bridge), m.all_groups(), 0, TimeInterval{from, to});
  return spliced(motion, std::move(steady), std::min(weight, 1.0));
}

ClipPtr frozen_hold(const ClipPtr& motion, double from, double to, double settle, double weight) {
  if (!motion) throw Error("frozen hold: no motion");
  const TimeInterval i = motion->interval();
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(settle) || from < i.start ||
      to < from || settle <= to || settle > i.end) {
    throw Error("frozen hold: needs " + format_number(i.start) + " <= from <= to < settle <= " +
                format_number(i.end) + " (the motion's interval), got " + format_number(from) +
                ", " + format_number(to) + ", " + format_number(settle));
  }
  if (!(weight >= 0.0 && weight <= 1.0)) throw Error("frozen hold: weight must lie in 0..1");
  if (weight == 0.0) return motion;
  const CharacterModel& m = motion->model();
  // Held still at `from`; what the motion moved over [from, to] is then carried by a space-warp
  // easing out over [to, settle], where the motion moves fast enough to hide it.
  std::vector<CompositeSegment> held;
  ClipPtr still = make_hold(motion, from, TimeInterval{from, to});
  if (to > from) held.emplace_back(still, m.all_groups(), 0, TimeInterval{from, to});
  TransitionSpec settle_in;
  settle_in.from = still;
  settle_in.to = motion;
  settle_in.interval = {to, settle};
  settle_in.groups = m.all_groups();
  settle_in.shapes.fill(TransitionShape::kWarp);
  held.emplace_back(make_transition(settle_in), m.all_groups(), 0, TimeInterval{to, settle});
  return spliced(motion, std::move(held), weight);
}

Handedness performed_hand(const BaseMotion& b) {
  return b.handedness == Handedness::kNone ? Handedness::kRight : b.handedness;
}

GestureMotion gesture_motion(const PreparedStyle& style, const ActionStart& start, Handedness hand,
                             std::span<const KeyTime> key_times, const GestureRepeat& repeat) {
  if (style.base_motions().empty()) throw Error(style.path() + ": no base motion");
  const PreparedBaseMotion& base = style.base_motions().front();
  const BaseMotion& b = *base.source;
  if (key_times.size() != b.key_times.size()) {
    throw Error("gesture: " + std::to_string(key_times.size()) +
                " key-times for a base motion with " + std::to_string(b.key_times.size()));
  }
  GestureMotion g;
  g.mirrored = hand != Handedness::kNone && hand != performed_hand(b);
  ClipPtr clip = g.mirrored ? make_mirror(base.clip) : base.clip;
  g.key_times.assign(key_times.begin(), key_times.end());
  ClipPtr timed = retime(clip, b.key_times, g.key_times);
  std::vector<FootPhase> phases = foot_phases(b);
  if (g.mirrored) phases = mirror_phases(style.model(), phases);
  if (repeat.cycles > 1) {
    timed = repeat_cycle(timed, g.key_times, repeat);
    phases = repeated_phases(phases, g.key_times, repeat);
    g.key_times = repeated_key_times(g.key_times, repeat);
  }
  g.motion = place_in_frame(timed, start.frame);
  StanceFit fit = fit_stance(g.motion, g.key_times, phases, start.pose);
  g.motion = fit.motion;
  g.phases = std::move(fit.phases);
  g.overrides = std::move(fit.overrides);
  g.notes = std::move(fit.notes);
  return g;
}

}  // namespace shaker::motion
