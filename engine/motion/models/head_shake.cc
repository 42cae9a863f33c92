// head-shake (thesis appendix B, 8.1.2, a gesture): the head turns to one side and shakes back and
// forth, as if in negation, then comes back to the front. One base motion per style (the thesis'
// three: a plain "no", dejected, disbelief); `repetitions` repeats the cycle from one side to the
// other and back (motion/gesture_repeat.h).
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "head-shake",
      .summary = "shake the head from side to side, as if in negation",
      .key_times = {"start", "shake", "stop", "end"},
      .achieve_goal = "shake",
      .release_goal = "stop",
      .timing = {GestureTiming::kRepeat, "repetitions",
                 "shakes (each from one side to the other and back), from shake to stop", "shake",
                 "stop", 6.0},
      .goals = {{"eyes-turned", "Head.eyes", "Chest", "shake", 0.01, false,
                 "Head.eyes where the style turns it against the chest, at the first swing"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), head_shake_model); }

}  // namespace

MotionModelEntry head_shake_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
