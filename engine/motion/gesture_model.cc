#include "motion/gesture_model.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "motion/base_motion_blend.h"
#include "motion/gesture.h"
#include "motion/style_invariants.h"
#include "motion/target_parameter.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

int key_index(const GestureRow& row, const std::string& name) {
  const auto it = std::find(row.key_times.begin(), row.key_times.end(), name);
  if (it == row.key_times.end()) throw Error(row.name + ": no key-time '" + name + "'");
  return int(it - row.key_times.begin());
}

const char* side_parameter(GestureSide side) {
  return side == GestureSide::kFoot ? "foot" : "hand";
}

// A point of the body as a goal names it, on the action's side (rows are written for the right).
BodyPoint sided_point(const CharacterModel& m, const std::string& handle, const std::string& on,
                      bool left) {
  BodyPoint p;
  if (!handle.empty()) {
    const Handle& h = m.handle(handle);
    p = {handle, h.bodypart, h.point};
  } else {
    p.bodypart = m.bodypart_index(on);
  }
  return left ? mirror_point(m, p) : p;
}

// The goal where the motion puts its handle at its key-time.
ActionGoal goal_from_motion(const CharacterModel& m, const GestureGoalDecl& d, const Clip& motion,
                            double seconds, int canonical, bool left) {
  Pose pose;
  motion.pose(seconds, pose);
  std::vector<Transform> w(size_t(m.bodypart_count()));
  world_transforms(m, pose, w);
  ActionGoal g;
  g.name = d.name;
  g.kind = GoalKind::kPosition;
  g.handle = sided_point(m, d.handle, "", left);
  g.canonical = canonical;
  g.tolerance = d.tolerance;
  const Vec3 at = w[size_t(g.handle.bodypart)].apply(g.handle.point);
  if (d.on.empty()) {
    g.target = at;
    if (d.floor) g.target.y = handle_position(m, m.rest_pose(), m.handle(g.handle.handle)).y;
    return g;
  }
  BodyPoint on = sided_point(m, "", d.on, left);
  const Transform& t = w[size_t(on.bodypart)];
  on.point = glm::conjugate(t.rotation) * (at - t.translation);
  g.target_point = on;
  return g;
}

// The key-times of one cycle, how often it repeats and how much of a shortened hold is steadied.
struct GestureTimingPlan {
  std::vector<KeyTime> times;
  GestureRepeat repeat;
  double steady = 0.0;
};

GestureTimingPlan plan_timing(const GestureRow& row, const BaseMotion& b, const ActionInputs& in,
                              std::span<const BoundParameter> params) {
  const GestureTimingDecl& timing = row.timing;
  GestureTimingPlan p{shifted_key_times(b, in.start.time), {}, 0.0};
  if (timing.kind != GestureTiming::kNone) {
    p.repeat.from = key_index(row, timing.from);
    p.repeat.to = key_index(row, timing.to);
  }
  const double authored =
      p.times[size_t(p.repeat.to)].seconds - p.times[size_t(p.repeat.from)].seconds;
  const double value =
      timing.kind == GestureTiming::kNone ? 0.0 : bound(params, timing.parameter).value.number;
  double cycle = authored;
  if (timing.kind == GestureTiming::kRepeat) p.repeat.cycles = int(std::lround(value));
  if (timing.kind == GestureTiming::kHold) {
    // What a shortened hold authors (a settle of the head), squeezed by s = hold / authored,
    // plays 1/s times as fast; kept by s^2 its speed falls with s and its acceleration stays
    // the authored one (check-watch's linear steadying keeps the speed, multiplies the
    // acceleration).
    cycle = value;
    const double s = value / authored;
    if (s < 1.0) p.steady = 1.0 - s * s;
  }
  if (timing.kind == GestureTiming::kCycles) {
    // Whole cycles, none squeezed below 3/4 of its authored length (a breath or sway played
    // faster reads as a twitch); a duration too short for one holds the pose still.
    const int n = int(std::floor(value / (0.75 * authored)));
    p.repeat.cycles = std::max(1, n);
    cycle = value / p.repeat.cycles;
    if (n == 0) p.steady = 1.0;
  }
  for (size_t k = size_t(p.repeat.to); k < p.times.size(); ++k)
    p.times[k].seconds += cycle - authored;
  snap_to_frames(p.times, in.start.time, in.fps);
  return p;
}

class GestureModel final : public MotionModel {
 public:
  GestureModel(const GestureRow& row, MotionModelEntry (*entry)()) : row_(row), entry_(entry()) {}

  const MotionModelEntry& entry() const override { return entry_; }

 protected:
  ParameterValue model_default(const ParameterDecl& d, const ActionInputs& in) const override {
    const BaseMotion& b = *in.style->base_motions().front().source;
    ParameterValue v;
    if (d.name == side_parameter(row_.side))
      v.word = performed_hand(b) == Handedness::kLeft ? "left" : "right";
    if (d.name == row_.timing.parameter) {
      v.number = row_.timing.kind == GestureTiming::kRepeat
                     ? 1.0
                     : b.key_times[size_t(key_index(row_, row_.timing.to))].seconds -
                           b.key_times[size_t(key_index(row_, row_.timing.from))].seconds;
    }
    if (row_.special.model_default && find_decl(row_.special.parameters, d.name))
      return row_.special.model_default(d, in);
    return v;
  }

  void validate_model(const ActionInputs& in, std::vector<Finding>& f) const override {
    for (const ParameterSetting& s : in.settings) {
      const ParameterDecl* d = find_decl(entry_.parameters, s.name);
      if (d && d->type == ParameterType::kTarget) {
        if (std::optional<Finding> missing = missing_target(s, in)) f.push_back(*missing);
      }
    }
    if (row_.timing.kind != GestureTiming::kRepeat) return;
    for (const ParameterSetting& s : in.settings) {
      if (s.name == row_.timing.parameter && s.value.number != std::round(s.value.number)) {
        f.push_back({s.name,
                     "parameter '" + s.name +
                         "' = " + format_value(*find_decl(entry_.parameters, s.name), s.value) +
                         " is not a whole number of cycles",
                     true});
      }
    }
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;

 private:
  const GestureRow& row_;
  MotionModelEntry entry_;
};

MotionModelOutput GestureModel::run(const ActionInputs& in,
                                    std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  const BaseMotion& b = *in.style->base_motions().front().source;
  const GestureTimingPlan plan = plan_timing(row_, b, in, params);
  Handedness side = Handedness::kNone;
  if (row_.side != GestureSide::kNone) {
    side = bound(params, side_parameter(row_.side)).value.word == "left" ? Handedness::kLeft
                                                                         : Handedness::kRight;
  }
  GestureMotion g = gesture_motion(*in.style, in.start, side, plan.times, plan.repeat);
  if (plan.steady > 0.0) {
    g.motion = steadied_hold(g.motion, g.key_times[size_t(plan.repeat.from)].seconds,
                             g.key_times[size_t(plan.repeat.to)].seconds, plan.steady);
  }

  MotionModelOutput out;
  if (row_.special.finish) row_.special.finish(in, params, g, out);
  out.motion = g.motion;
  out.key_times = g.key_times;
  out.invariants = footstep_invariants(m, *g.motion, g.key_times, g.phases, g.overrides);
  for (ActionInvariant& inv :
       style_invariants(m, in.style->style(), *g.motion, g.key_times, g.mirrored)) {
    out.invariants.push_back(std::move(inv));
  }
  out.reports = g.notes;
  for (const GestureGoalDecl& d : row_.goals) {
    const int k = key_index(row_, d.key_time);
    out.goals.push_back(goal_from_motion(m, d, *g.motion, g.key_times[size_t(k)].seconds, k,
                                         side == Handedness::kLeft));
  }
  // The achieve-goal's pose is bracketed, so that what the clean-up does for other actions (a
  // reach's palm, a gaze) does not carry its displacement into this gesture's goals (15-60 mm
  // off without).
  out.brackets = {{double(key_index(row_, row_.achieve_goal)), m.all_groups()}};
  return out;
}

}  // namespace

MotionModelEntry gesture_entry(const GestureRow& row, std::unique_ptr<MotionModel> (*factory)()) {
  MotionModelEntry e;
  e.name = row.name;
  e.summary = row.summary;
  e.requirements.motion_model = row.name;
  e.requirements.key_times = row.key_times;
  e.requirements.handedness = row.side != GestureSide::kNone;
  if (row.side != GestureSide::kNone) {
    ParameterDecl side =
        declare(side_parameter(row.side), ParameterType::kEnumeration, "", row.side_summary);
    side.choices = {"left", "right"};
    e.parameters.push_back(side);
  }
  if (row.timing.kind == GestureTiming::kHold || row.timing.kind == GestureTiming::kCycles) {
    ParameterDecl hold =
        declare(row.timing.parameter, ParameterType::kDuration, "s", row.timing.summary);
    hold.max = row.timing.max;
    e.parameters.push_back(hold);
  }
  if (row.timing.kind == GestureTiming::kRepeat) {
    ParameterDecl cycles =
        declare(row.timing.parameter, ParameterType::kScalar, "", row.timing.summary);
    cycles.min = 1.0;
    cycles.max = row.timing.max;
    e.parameters.push_back(cycles);
  }
  for (const GestureGoalDecl& g : row.goals)
    e.goals.push_back({g.name, GoalKind::kPosition, g.summary, g.key_time, g.tolerance});
  e.parameters.insert(e.parameters.end(), row.special.parameters.begin(),
                      row.special.parameters.end());
  e.goals.insert(e.goals.end(), row.special.goals.begin(), row.special.goals.end());
  e.achieve_goal = row.achieve_goal;
  e.release_goal = row.release_goal;
  e.align_key_time = row.key_times.front();
  e.factory = factory;
  return e;
}

std::unique_ptr<MotionModel> make_gesture_model(const GestureRow& row,
                                                MotionModelEntry (*entry)()) {
  return std::make_unique<GestureModel>(row, entry);
}

}  // namespace shaker::motion
