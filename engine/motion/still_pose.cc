#include "motion/still_pose.h"

#include "clip/hold.h"
#include "clip/recorder.h"

namespace shaker::motion {

ClipPtr still_pose(const CharacterModel& model, const Pose& pose, TimeInterval interval) {
  FrameRecorder recorder(model, 30.0, interval.start, 1, model.all_groups());
  recorder.record(0, pose);
  return make_hold(recorder.finish(), interval.start, interval);
}

}  // namespace shaker::motion
