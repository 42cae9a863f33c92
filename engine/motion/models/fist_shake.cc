// fist-shake (thesis appendix B, 8.1.2, a gesture): the actor raises a fist and shakes it in
// anger. One base motion per style; `hand` mirrors it; repetitions counts the shakes (the cycle
// between raise and shaken, authored to end in the pose it starts from).
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "fist-shake",
      .summary = "raise a fist and shake it in anger; lower it",
      .key_times = {"start", "raise", "shaken", "end"},
      .achieve_goal = "raise",
      .release_goal = "shaken",
      .side = GestureSide::kHand,
      .side_summary = "the hand that shakes its fist (the other mirrors the base motion)",
      .timing = {GestureTiming::kRepeat, "repetitions",
                 "shakes of the fist (the cycle from raise to shaken)", "raise", "shaken", 12.0},
      .goals = {{"fist", "R_Hand.palm", "Chest", "raise", 0.01, false,
                 "the raised fist (R_Hand.palm) where the style holds it before the chest, at "
                 "raise"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), fist_shake_model); }

}  // namespace

MotionModelEntry fist_shake_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
