// sigh (thesis appendix B, 8.1.2, a gesture): an exaggerated sigh — a breath drawn in with the
// chest and shoulders rising and the head tipping back, then let out as the body slumps; a
// moment slumped, and back. One base motion per style; hold-duration stretches the slump.
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "sigh",
      .summary = "draw a deep breath, let it out and slump; recover",
      .key_times = {"start", "inhale", "exhale", "recover", "end"},
      .achieve_goal = "inhale",
      .release_goal = "recover",
      .timing = {GestureTiming::kHold, "hold-duration",
                 "seconds slumped after the breath out, from exhale to recover", "exhale",
                 "recover", 10.0},
      // At the achieve-goal, which the gesture's bracket keys (a goal later in the action would be
      // bent by the successor's first clean-up key, the displacement reaching back to the bracket).
      .goals = {{"head-raised", "Head.eyes", "Waist", "inhale", 0.01, false,
                 "Head.eyes where the style's breath in lifts it against the waist, at inhale"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), sigh_model); }

}  // namespace

MotionModelEntry sigh_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
