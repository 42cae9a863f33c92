#include "motion/base_motion_blend.h"

#include <cmath>

#include "clip/mix.h"
#include "clip/time_warp.h"
#include "core/error.h"

namespace shaker::motion {

namespace {

void check_inputs(std::span<const WeightedClip> inputs) {
  if (inputs.empty()) throw Error("blend of base motions: no base motions");
  double total = 0.0;
  for (const WeightedClip& w : inputs) {
    if (!w.clip) throw Error("blend of base motions: a null clip");
    if (!(w.weight >= 0.0)) throw Error("blend of base motions: a negative weight");
    if (w.key_times.size() != inputs[0].key_times.size() || w.key_times.empty()) {
      throw Error("blend of base motions: the base motions' key-time counts differ");
    }
    for (size_t k = 0; k < w.key_times.size(); ++k) {
      if (w.key_times[k].name != inputs[0].key_times[k].name) {
        throw Error("blend of base motions: key-time '" + w.key_times[k].name + "' where '" +
                    inputs[0].key_times[k].name + "' was expected");
      }
    }
    total += w.weight;
  }
  if (std::abs(total - 1.0) > 1e-9) {
    throw Error("blend of base motions: weights sum to " + format_number(total) + ", not 1");
  }
}

}  // namespace

std::vector<KeyTime> blend_key_times(std::span<const WeightedClip> inputs, double start_time) {
  std::vector<KeyTime> out(inputs[0].key_times.begin(), inputs[0].key_times.end());
  for (size_t k = 0; k < out.size(); ++k) {
    double t = 0.0;
    for (const WeightedClip& w : inputs) t += w.weight * w.key_times[k].seconds;
    out[k].seconds = t;
  }
  const double shift = start_time - out[0].seconds;
  for (KeyTime& k : out) k.seconds += shift;
  return out;
}

void snap_to_frames(std::vector<KeyTime>& key_times, double start, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw Error("key-times: the frame rate must be positive");
  long previous = -1;
  for (KeyTime& k : key_times) {
    long f = std::lround((k.seconds - start) * fps);
    if (f <= previous) f = previous + 1;
    previous = f;
    k.seconds = start + double(f) / fps;
  }
}

ClipPtr retime(const ClipPtr& clip, std::span<const KeyTime> key_times,
               std::span<const KeyTime> target) {
  std::vector<TimeWarpKey> keys;
  for (size_t k = 0; k < key_times.size(); ++k) {
    keys.push_back({key_times[k].seconds, target[k].seconds});
  }
  return make_time_warp(clip, std::move(keys));
}

BlendedMotion blend_base_motions(std::span<const WeightedClip> inputs,
                                 std::span<const KeyTime> key_times) {
  check_inputs(inputs);
  if (key_times.size() != inputs[0].key_times.size()) {
    throw Error("blend of base motions: " + std::to_string(key_times.size()) +
                " target key-times for base motions with " +
                std::to_string(inputs[0].key_times.size()));
  }
  BlendedMotion out;
  out.key_times.assign(key_times.begin(), key_times.end());
  double accumulated = 0.0;
  for (const WeightedClip& w : inputs) {
    if (w.weight <= 0.0) continue;
    ClipPtr c = retime(w.clip, w.key_times, out.key_times);
    accumulated += w.weight;
    if (!out.clip) {
      out.clip = std::move(c);
      continue;
    }
    // slerp(acc, c, w / W) keeps the running combination convex: acc holds the earlier
    // weights in proportion, c enters with its share of the total so far.
    const double u = w.weight / accumulated;
    out.clip = make_mix(out.clip, c, uniform_weights(out.clip->model(), u));
  }
  return out;
}

}  // namespace shaker::motion
