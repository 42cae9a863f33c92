// arms-akimbo (thesis appendix B, 8.1.2, a gesture): "folds the actor's arms and sways for a
// while" — the thesis' own arms-akimbo is the fold-arms of its figure 6-2, and so is this one:
// the forearms cross in front of the chest, each hand tucked against the other upper arm, the
// body sways from foot to foot, and the arms unfold. One base motion per style; hold-duration is
// filled with whole sway cycles, each stretched to fit.
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "arms-akimbo",
      .summary = "fold the arms across the chest and sway for a while; unfold them",
      .key_times = {"start", "fold", "unfold", "end"},
      .achieve_goal = "fold",
      .release_goal = "unfold",
      .timing = {GestureTiming::kCycles, "hold-duration",
                 "seconds the arms stay folded, swaying (whole sway cycles, each stretched to fit)",
                 "fold", "unfold", 20.0},
      .goals = {{"left-hand-tucked", "L_Hand.palm", "R_Bicep", "fold", 0.01, false,
                 "L_Hand.palm against the right upper arm where the style tucks it, at fold"},
                {"right-hand-tucked", "R_Hand.palm", "L_Bicep", "fold", 0.01, false,
                 "R_Hand.palm against the left upper arm where the style tucks it, at fold"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), arms_akimbo_model); }

}  // namespace

MotionModelEntry arms_akimbo_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
