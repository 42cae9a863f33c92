// shrug (thesis appendix B, 8.1.2, a gesture): both shoulders rise, the forearms turn out with
// the palms up, a moment's hold, and everything drops back. One base motion per style; no side;
// hold-duration stretches the moment between up and down.
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "shrug",
      .summary = "raise both shoulders, palms turned up and out; hold; drop them",
      .key_times = {"start", "up", "down", "end"},
      .achieve_goal = "up",
      .release_goal = "down",
      .timing = {GestureTiming::kHold, "hold-duration",
                 "seconds the shoulders stay up, from up to down", "up", "down", 10.0},
      .goals = {{"left-palm", "L_Hand.palm", "Waist", "up", 0.01, false,
                 "L_Hand.palm where the style holds it beside the hip, at up"},
                {"right-palm", "R_Hand.palm", "Waist", "up", 0.01, false,
                 "R_Hand.palm where the style holds it beside the hip, at up"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), shrug_model); }

}  // namespace

MotionModelEntry shrug_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
