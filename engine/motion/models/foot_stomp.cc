// foot-stomp (thesis appendix B, 8.1.2, a gesture): the actor stomps a foot as if in a tantrum —
// the weight goes onto the other foot, the stomping foot lifts and strikes the floor where it
// stood, the other foot planted throughout. One base motion per style (its `handedness` names the
// stomping foot); `foot` mirrors it; repetitions counts the stomps (the cycle from set, the
// weight on the standing foot, to struck, the same again after the strike).
#include "motion/gesture_model.h"
#include "motion/models/models.h"

namespace shaker::motion {

namespace {

const GestureRow& row() {
  static const GestureRow r = {
      .name = "foot-stomp",
      .summary = "stomp a foot as if in a tantrum; the other stays planted",
      .key_times = {"start", "set", "strike", "struck", "end"},
      .achieve_goal = "strike",
      .release_goal = "struck",
      .side = GestureSide::kFoot,
      .side_summary = "the foot that stomps (the other mirrors the base motion)",
      .timing = {GestureTiming::kRepeat, "repetitions", "stomps (the cycle from set to struck)",
                 "set", "struck", 8.0},
      .goals = {{"strike", "R_Foot.ball", "", "strike", 0.01, true,
                 "the stomping foot's ball on the floor where it strikes, at strike"}},
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), foot_stomp_model); }

}  // namespace

MotionModelEntry foot_stomp_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
