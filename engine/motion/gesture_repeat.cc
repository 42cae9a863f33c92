#include "motion/gesture_repeat.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clip/composite.h"
#include "clip/time_warp.h"
#include "clip/transition.h"
#include "core/error.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

void check_repeat(std::span<const KeyTime> key_times, const GestureRepeat& r) {
  if (r.from < 0 || r.to <= r.from || size_t(r.to) >= key_times.size()) {
    throw Error("gesture repetition: key-times " + std::to_string(r.from) + ".." +
                std::to_string(r.to) + " do not bound a cycle of " +
                std::to_string(key_times.size()) + " key-times");
  }
  if (r.cycles < 1) {
    throw Error("gesture repetition: expected at least 1 cycle, found " + std::to_string(r.cycles));
  }
}

// A Hermite from `out`'s pose and velocity at `at - half` to `in`'s at `at + half`.
ClipPtr seam_bridge(const ClipPtr& out, const ClipPtr& in, double at, double half) {
  TransitionSpec bridge;
  bridge.from = out;
  bridge.to = in;
  bridge.interval = {at - half, at + half};
  bridge.groups = out->model().all_groups();
  bridge.shapes.fill(TransitionShape::kPoseToPose);
  return make_transition(bridge);
}

}  // namespace

ClipPtr repeat_cycle(const ClipPtr& clip, std::span<const KeyTime> key_times,
                     const GestureRepeat& r) {
  check_repeat(key_times, r);
  if (r.cycles == 1) return clip;
  const CharacterModel& m = clip->model();
  const GroupSet all = m.all_groups();
  const double a = key_times[size_t(r.from)].seconds, b = key_times[size_t(r.to)].seconds;
  const double period = b - a;
  const double half = std::min(0.15, period / 4.0);
  const TimeInterval i = clip->interval();
  // Copy k plays the clip shifted by k periods; it is shown from its seam with copy k - 1 (its
  // `a`) to its seam with copy k + 1 (its `b`), the first from the start, the last to the end.
  std::vector<ClipPtr> copies;
  for (int k = 0; k < r.cycles; ++k)
    copies.push_back(k == 0 ? clip : make_time_shift(clip, a, a + k * period));
  std::vector<CompositeSegment> segments;
  double shown_from = i.start;
  for (int k = 0; k < r.cycles; ++k) {
    const double seam = b + k * period;  // copy k's `b`, copy k + 1's `a`
    const bool last = k + 1 == r.cycles;
    const double shown_to = last ? i.end + (r.cycles - 1) * period : seam - half;
    segments.emplace_back(copies[size_t(k)], all, 0, TimeInterval{shown_from, shown_to});
    if (last) break;
    segments.emplace_back(seam_bridge(copies[size_t(k)], copies[size_t(k) + 1], seam, half), all, 0,
                          TimeInterval{seam - half, seam + half});
    shown_from = seam + half;
  }
  return make_composite(m, std::move(segments));
}

std::vector<KeyTime> repeated_key_times(std::span<const KeyTime> key_times,
                                        const GestureRepeat& r) {
  check_repeat(key_times, r);
  std::vector<KeyTime> out(key_times.begin(), key_times.end());
  const double extra =
      (r.cycles - 1) * (key_times[size_t(r.to)].seconds - key_times[size_t(r.from)].seconds);
  for (size_t k = size_t(r.to); k < out.size(); ++k) out[k].seconds += extra;
  return out;
}

std::vector<FootPhase> repeated_phases(std::span<const FootPhase> phases,
                                       std::span<const KeyTime> key_times, const GestureRepeat& r) {
  const std::vector<KeyTime> repeated = repeated_key_times(key_times, r);
  const double a = key_times[size_t(r.from)].seconds, b = key_times[size_t(r.to)].seconds;
  const double period = b - a, extra = (r.cycles - 1) * period;
  // In seconds: before the cycle as it was, the cycle's part once per cycle, after it shifted.
  std::vector<FootPhase> pieces;
  const auto add = [&](const FootPhase& p, double from, double to) {
    if (to > from) {
      pieces.push_back({p.foot, p.state, seconds_to_canonical(repeated, from),
                        seconds_to_canonical(repeated, to)});
    }
  };
  for (const FootPhase& p : phases) {
    const double from = canonical_to_seconds(key_times, p.from);
    const double to = canonical_to_seconds(key_times, p.to);
    add(p, from, std::min(to, a));
    for (int k = 0; k < r.cycles; ++k)
      add(p, std::max(from, a) + k * period, std::min(to, b) + k * period);
    add(p, std::max(from, b) + extra, to + extra);
  }
  std::stable_sort(pieces.begin(), pieces.end(), [](const FootPhase& x, const FootPhase& y) {
    return x.foot != y.foot ? x.foot < y.foot : x.from < y.from;
  });
  std::vector<FootPhase> out;
  for (const FootPhase& p : pieces) {
    if (!out.empty() && out.back().foot == p.foot && out.back().state == p.state &&
        std::abs(out.back().to - p.from) < 1e-9) {
      out.back().to = p.to;
    } else {
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace shaker::motion
