// motionless (thesis 8.1.2, 7.2.3: the rock that just lies there): the actor holds still in the
// pose it is in for a duration, each foot on the floor planted where it stands, so a script can
// wait without the actor drifting. The style gives only the settle — `start` to `still`, where a
// transition into the action ends and any momentum the predecessor left has died away — and
// the default duration; its base motion is never played.
#include <algorithm>

#include "motion/base_motion_blend.h"
#include "motion/models/models.h"
#include "motion/stance.h"
#include "motion/still_pose.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "still", "end"};
constexpr int kStill = 1, kEnd = 2;
// A foot whose ball and heel are both within this of their rest height is on the floor (and
// planted); one higher is left in the air.
constexpr double kOnFloor = 0.02;
// The eyes and the balls within this of where they were when the action began, at `end`. (Not
// the palms: the clean-up bends a straight elbow 0.05 rad off its limit wherever it solves an
// arm, ik/solver.h, so after a predecessor whose arms it solved the final-cut's palms hang
// ~16 mm from the rough-cut's — still, but not where the rough-cut held them.)
constexpr double kHeldTolerance = 0.001;
constexpr const char* kHeldHandles[] = {"Head.eyes", "L_Foot.ball", "R_Foot.ball"};

MotionModelEntry make_entry();

bool on_floor(const CharacterModel& m, const FootPlacement& p, double floor_y) {
  const Pose rest = m.rest_pose();
  const double ball = handle_position(m, rest, m.handle(ball_handle(m, p.foot))).y;
  const double heel = handle_position(m, rest, m.handle(heel_handle(m, p.foot))).y;
  return p.ball.y - floor_y <= ball + kOnFloor && p.heel.y - floor_y <= heel + kOnFloor;
}

class Motionless final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  ParameterValue model_default(const ParameterDecl&, const ActionInputs& in) const override {
    const BaseMotion& b = *in.style->base_motions().front().source;
    ParameterValue v;
    v.number = b.key_times[kEnd].seconds - b.key_times[kStill].seconds;
    return v;
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override {
    const CharacterModel& m = *in.model;
    const BaseMotion& b = *in.style->base_motions().front().source;
    std::vector<KeyTime> times = b.key_times;
    const double t0 = in.start.time;
    times[0].seconds = t0;
    times[kStill].seconds = t0 + (b.key_times[kStill].seconds - b.key_times[0].seconds);
    times[kEnd].seconds = times[kStill].seconds + bound(params, "duration").value.number;
    snap_to_frames(times, t0, in.fps);

    MotionModelOutput out;
    out.motion = still_pose(m, in.start.pose, {t0, times[kEnd].seconds});
    out.key_times = times;
    std::vector<FootPhase> phases;
    std::vector<PlantOverride> at;
    for (const FootPlacement& p : measure_stance(m, in.start.pose)) {
      if (!on_floor(m, p, in.start.frame.origin.y)) {
        out.reports.push_back(m.bodypart(p.foot).name + ": in the air; held, not planted");
        continue;
      }
      phases.push_back({p.foot, FootState::kFlat, 0.0, double(kEnd)});
      at.push_back({p.foot, p.ball, p.heel, p.heading});
    }
    out.invariants = footstep_invariants(m, *out.motion, times, phases, at);
    for (const char* name : kHeldHandles) {
      const Handle& h = m.handle(name);
      ActionGoal goal;
      goal.name = std::string(name) + " held";
      goal.handle = {name, h.bodypart, h.point};
      goal.canonical = kEnd;
      goal.target = handle_position(m, in.start.pose, h);
      goal.tolerance = kHeldTolerance;
      out.goals.push_back(goal);
    }
    out.brackets = still_brackets(m, times, kStill, kEnd, in.fps);
    return out;
  }
};

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "motionless";
  e.summary = "hold still in the current pose for a duration, the feet planted where they stand";
  e.requirements.motion_model = "motionless";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  ParameterDecl duration =
      declare("duration", ParameterType::kDuration, "s", "seconds held still, from still to end");
  duration.min = 0.0;
  duration.max = 600.0;
  e.parameters = {duration};
  for (const char* name : kHeldHandles) {
    e.goals.push_back({std::string(name) + " held", GoalKind::kPosition,
                       std::string(name) + " where it was when the action began", "end",
                       kHeldTolerance});
  }
  e.achieve_goal = "still";
  e.release_goal = "end";
  e.align_key_time = "start";
  // The transition in lasts the style's settle, whatever the pose: a Hermite from the
  // predecessor's pose and velocity to the held pose at rest.
  e.transition_duration = TransitionDuration::kConstant;
  e.transition_geometry = TransitionGeometry::kPoseToPose;
  e.factory = [] { return std::unique_ptr<MotionModel>(new Motionless()); };
  return e;
}

}  // namespace

MotionModelEntry motionless_model() { return make_entry(); }

}  // namespace shaker::motion
