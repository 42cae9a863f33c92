#include "motion/action_clock.h"

#include <cmath>

#include "core/error.h"
#include "style/canonical_time.h"

namespace shaker::motion {

double ActionClock::seconds(double c) const {
  if (pauses.empty()) return canonical_to_seconds(key_times, c);
  const double last = double(key_times.size()) - 1.0;
  if (!(c >= 0.0 && c <= last)) canonical_to_seconds(key_times, c);  // throws its message
  const int k = std::min(int(std::floor(c)), int(key_times.size()) - 2);
  double inside = 0.0, before = 0.0;
  for (const Pause& p : pauses) {
    if (p.canonical >= k && p.canonical < k + 1) inside += p.seconds;
    if (p.canonical >= k && p.canonical < c) before += p.seconds;
  }
  const double moving = key_times[k + 1].seconds - key_times[k].seconds - inside;
  return key_times[k].seconds + moving * (c - k) + before;
}

std::vector<KeyTime> paused_key_times(std::span<const KeyTime> key_times,
                                      std::span<const Pause> pauses) {
  std::vector<KeyTime> out(key_times.begin(), key_times.end());
  for (size_t k = 0; k < out.size(); ++k) {
    for (const Pause& p : pauses) {
      if (p.canonical < double(k)) out[k].seconds += p.seconds;
    }
  }
  return out;
}

}  // namespace shaker::motion
