// catch-breath (thesis appendix B, 8.1.2, a gesture): the actor bends over, hands on the thighs
// above the knees, and pants in exhaustion, then straightens up. One base motion per style;
// hold-duration is filled with whole breaths (the cycle between bent and rise), each stretched
// to fit.
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "catch-breath",
      .summary = "bend over, hands on the thighs, and pant; straighten up",
      .key_times = {"start", "bent", "rise", "end"},
      .achieve_goal = "bent",
      .release_goal = "rise",
      .timing = {GestureTiming::kCycles, "hold-duration",
                 "seconds bent over panting (whole breaths, each stretched to fit)", "bent", "rise",
                 20.0},
      .goals = {{"left-hand-on-thigh", "L_Hand.palm", "L_Thigh", "bent", 0.01, false,
                 "L_Hand.palm on the left thigh where the style rests it, at bent"},
                {"right-hand-on-thigh", "R_Hand.palm", "R_Thigh", "bent", 0.01, false,
                 "R_Hand.palm on the right thigh where the style rests it, at bent"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), catch_breath_model); }

}  // namespace

MotionModelEntry catch_breath_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
