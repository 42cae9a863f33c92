#include "quality/action_metrics.h"

#include <algorithm>
#include <cmath>

#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::quality {

namespace {

// Frames [first, last] whose times lie in [from, to] seconds (a tolerance of a nanosecond, as
// the interval ends are computed from key-times).
bool frame_range(const MotionFrames& m, double from, double to, int& first, int& last) {
  const double a = (from - m.start) * m.fps, b = (to - m.start) * m.fps;
  first = std::max(0, int(std::ceil(a - 1e-6)));
  last = std::min(int(m.poses.size()) - 1, int(std::floor(b + 1e-6)));
  return first <= last;
}

Goal to_goal(const CharacterModel& model, const MotionFrames& m, const motion::ActionGoal& g,
             std::span<const KeyTime> key_times) {
  Goal q;
  q.name = g.name;
  q.kind = g.kind == motion::GoalKind::kPosition ? GoalKind::kPosition : GoalKind::kDirection;
  q.handle = g.handle.handle;
  q.time = canonical_to_seconds(key_times, g.canonical);
  q.target = g.target;
  q.axis = g.axis;
  q.tolerance = g.tolerance;
  if (g.target_point) {
    const int f =
        std::clamp(int(std::lround((q.time - m.start) * m.fps)), 0, int(m.poses.size()) - 1);
    q.target =
        world_point(model, m.poses[size_t(f)], g.target_point->bodypart, g.target_point->point);
  }
  return q;
}

}  // namespace

ActorMeasureInputs actor_measure_inputs(const script::ActorModel& actor,
                                        const script::ActorState& state,
                                        const script::FinalCut& cut) {
  ActorMeasureInputs in;
  in.motion = sample_clip(*cut.clip, cut.clip->frames().fps);
  for (const script::PerformedAction& a : state.actions) {
    for (const motion::ActionInvariant& inv : a.output.invariants) {
      if (!inv.plant) continue;
      const TimeInterval s = motion::invariant_seconds(inv, a.output.key_times);
      Plant p{inv.handle.handle, 0, 0};
      if (frame_range(in.motion, s.start, s.end, p.first_frame, p.last_frame)) {
        in.plants.push_back(p);
      }
    }
    for (const motion::ActionGoal& g : a.output.goals) {
      in.goals.push_back(to_goal(*actor.character, in.motion, g, a.output.key_times));
    }
  }
  return in;
}

Metrics measure_actor(const script::ActorModel& actor, const script::ActorState& state,
                      const script::FinalCut& cut, const MetricOptions& options) {
  const ActorMeasureInputs in = actor_measure_inputs(actor, state, cut);
  return measure_motion(in.motion, in.plants, in.goals, options);
}

}  // namespace shaker::quality
