// ah-ha (thesis appendix B, 8.1.2, a gesture): a sudden flash of inspiration — the hand swings
// up beside the head (in place of an outstretched index finger), the head lifts, a moment's hold,
// and the hand comes down. One base motion per style; `hand` mirrors it; hold-duration stretches
// the moment between up and down.
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "ah-ha",
      .summary = "swing a hand up beside the head in a flash of inspiration; hold; lower it",
      .key_times = {"start", "up", "down", "end"},
      .achieve_goal = "up",
      .release_goal = "down",
      .side = GestureSide::kHand,
      .side_summary = "the hand that swings up (the other mirrors the base motion)",
      .timing = {GestureTiming::kHold, "hold-duration",
                 "seconds the hand stays up, from up to down", "up", "down", 10.0},
      .goals = {{"fingertip", "R_Hand.fingertip", "Chest", "up", 0.01, false,
                 "the raised hand's fingertip where the style holds it beside the head, at up"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), ah_ha_model); }

}  // namespace

MotionModelEntry ah_ha_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
