// An action's clock: canonical time (thesis 5.1.1.3) to seconds of animation time through its
// key-times, and through the pauses the script put in it (6.3.1). A pause stops the action at
// canonical time C for S seconds: what lies at C or before keeps its time, what lies after
// plays S seconds later, so invariants and later events shift with the pause and the pause
// follows the action when its timing changes. The key-times are the real ones (pauses
// included); within the segment of key-times that holds a pause, the moving part is linear in
// canonical time.
#pragma once

#include <span>
#include <vector>

#include "style/style.h"

namespace shaker::motion {

struct Pause {
  double canonical = 0.0;
  double seconds = 0.0;
  bool operator==(const Pause&) const = default;
};

struct ActionClock {
  std::span<const KeyTime> key_times;
  std::span<const Pause> pauses;  // in canonical order
  // Throws shaker::Error outside [0, key-time count - 1].
  double seconds(double canonical) const;
};

// The key-times once the pauses are in: each after a pause S seconds later.
std::vector<KeyTime> paused_key_times(std::span<const KeyTime> key_times,
                                      std::span<const Pause> pauses);

}  // namespace shaker::motion
