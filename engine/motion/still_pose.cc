#include "motion/still_pose.h"

#include "clip/hold.h"
#include "clip/recorder.h"

namespace shaker::motion {

ClipPtr still_pose(const CharacterModel& model, const Pose& pose, TimeInterval interval) {
  FrameRecorder recorder(model, 30.0, interval.start, 1, model.all_groups());
  recorder.record(0, pose);
  return make_hold(recorder.finish(), interval.start, interval);
}

std::vector<BracketTime> still_brackets(const CharacterModel& model,
                                        std::span<const KeyTime> key_times, int from, int to,
                                        double fps) {
  const GroupSet all = model.all_groups();
  const double seconds = key_times[size_t(to)].seconds - key_times[size_t(from)].seconds;
  if (seconds < 3.0 / fps) return {{double(from), all}, {double(to), all}};
  const double frame = (1.0 / fps) / seconds * (to - from);  // one frame in canonical time
  return {{double(from), all}, {from + frame, all}, {to - frame, all}, {double(to), all}};
}

}  // namespace shaker::motion
