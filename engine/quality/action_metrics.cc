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
             const motion::ActionClock& clock, const script::FinalCut& cut) {
  Goal q;
  q.name = g.name;
  q.kind = g.kind == motion::GoalKind::kPosition ? GoalKind::kPosition : GoalKind::kDirection;
  q.handle = g.handle.handle;
  q.time = clock.seconds(g.canonical);
  if (cut.to_final_time) q.time = cut.to_final_time(q.time);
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

// The height of the surface a plant invariant stands on: how far its nail lies above the
// handle's height at rest (motion/footsteps.h puts plants on the floor at that height; a jump
// onto a platform raises them).
double plant_surface(const CharacterModel& model, const motion::ActionInvariant& inv) {
  if (inv.kind != motion::InvariantKind::kNail) return 0.0;
  const double rest =
      world_point(model, model.rest_pose(), inv.handle.bodypart, inv.handle.point).y;
  const double surface = inv.point.y - rest;
  return std::abs(surface) < 1e-6 ? 0.0 : surface;
}

// One plant per stretch of a handle on the floor: an action's plant that the next action's
// carries on across the transition between them (they share the switch frame) is one plant.
std::vector<Plant> merge_plants(std::vector<Plant> plants) {
  std::stable_sort(plants.begin(), plants.end(), [](const Plant& a, const Plant& b) {
    return a.handle != b.handle ? a.handle < b.handle : a.first_frame < b.first_frame;
  });
  std::vector<Plant> out;
  for (const Plant& p : plants) {
    if (!out.empty() && out.back().handle == p.handle && p.first_frame <= out.back().last_frame) {
      out.back().last_frame = std::max(out.back().last_frame, p.last_frame);
    } else {
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace

ActorMeasureInputs actor_measure_inputs(const script::ActorModel& actor,
                                        const script::ActorState& state,
                                        const script::FinalCut& cut) {
  ActorMeasureInputs in;
  in.motion = sample_clip(*cut.clip, cut.clip->frames().fps);
  const std::vector<const script::PerformedAction*> actions = script::all_actions(state);
  for (size_t i = 0; i < actions.size(); ++i) {
    const script::PerformedAction& a = *actions[i];
    for (const motion::ActionInvariant& inv : a.output.invariants) {
      if (!inv.plant) continue;
      std::optional<TimeInterval> s = script::active_seconds(a, inv);
      if (s && cut.to_final_time)
        s = TimeInterval{cut.to_final_time(s->start), cut.to_final_time(s->end)};
      Plant p{inv.handle.handle, 0, 0, plant_surface(*actor.character, inv)};
      if (s && frame_range(in.motion, s->start, s->end, p.first_frame, p.last_frame)) {
        in.plants.push_back(p);
      }
    }
    for (const motion::ActionGoal& g : a.output.goals) {
      // A goal on a group the script gave to a layer or a hold is not measured against it.
      if (script::gave_away(a, g.handle.bodypart, a.clock().seconds(g.canonical))) continue;
      in.goals.push_back(to_goal(*actor.character, in.motion, g, a.clock(), cut));
      // Goal names are unique over the script: "2.palm" is the second action's palm (the
      // layered actions numbered after level 0's).
      if (actions.size() > 1) in.goals.back().name = std::to_string(i + 1) + "." + g.name;
    }
  }
  in.plants = merge_plants(std::move(in.plants));
  return in;
}

ActorMeasureInputs slice_measure_inputs(const ActorMeasureInputs& in, const TimeInterval& span) {
  ActorMeasureInputs out;
  out.motion.model = in.motion.model;
  out.motion.fps = in.motion.fps;
  int first = 0, last = -1;
  if (!frame_range(in.motion, span.start, span.end, first, last)) return out;
  out.motion.start = in.motion.start + first / in.motion.fps;
  out.motion.poses.assign(in.motion.poses.begin() + first, in.motion.poses.begin() + last + 1);
  for (const Plant& p : in.plants) {
    const int a = std::max(p.first_frame, first), b = std::min(p.last_frame, last);
    if (a <= b) out.plants.push_back({p.handle, a - first, b - first, p.surface});
  }
  for (const Goal& g : in.goals) {
    if (g.time >= span.start - 1e-9 && g.time <= span.end + 1e-9) out.goals.push_back(g);
  }
  return out;
}

Metrics measure_actor(const script::ActorModel& actor, const script::ActorState& state,
                      const script::FinalCut& cut, const MetricOptions& options) {
  const ActorMeasureInputs in = actor_measure_inputs(actor, state, cut);
  return measure_motion(in.motion, in.plants, in.goals, options);
}

}  // namespace shaker::quality
