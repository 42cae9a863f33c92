// Canonical time (thesis 5.1.1.3): a real number in [0, key-time count - 1]; canonical time
// i + f lies the fraction f of the way from key-time i to key-time i + 1. Motion models keep
// tweaks, invariants and transitions in canonical time so that they follow the action when its
// timing changes. Key-times must be at least two, finite and strictly increasing (a validated
// style's are); inputs outside the range are errors, not extrapolated.
#pragma once

#include <span>
#include <string_view>

#include "style/style.h"

namespace shaker {

double canonical_to_seconds(std::span<const KeyTime> key_times, double canonical);
double seconds_to_canonical(std::span<const KeyTime> key_times, double seconds);

// The index of a key-time by name, i.e. its canonical time; throws with a did-you-mean.
int key_time_index(const BaseMotion& base_motion, std::string_view name);
double key_time_seconds(const BaseMotion& base_motion, std::string_view name);

}  // namespace shaker
