// relief-wipe (thesis appendix B, 8.1.2, a gesture): the actor wipes the back of a hand across
// the brow, in relief, and lets the arm fall. One base motion per style, performed with the right
// hand; the left mirrors it. The goal holds the hand where the style puts it against the head
// where the wipe begins (the achieve-goal, which the gesture's bracket keys; at `wiped`, where the
// transition out begins, the successor's first invariants would already be bending it).
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "relief-wipe",
      .summary = "wipe the back of a hand across the brow, in relief",
      .key_times = {"start", "brow", "wiped", "end"},
      .achieve_goal = "brow",
      .release_goal = "wiped",
      .side = GestureSide::kHand,
      .side_summary = "the hand that wipes (the other mirrors the base motion)",
      .goals = {{"hand-at-brow", "R_Hand.palm", "Head", "brow", 0.01, false,
                 "the wiping hand where the style puts it on the brow (opposite side), at brow"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), relief_wipe_model); }

}  // namespace

MotionModelEntry relief_wipe_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
