// rest: the actor goes to the humanoid's rest stance — upright, arms hanging, feet parallel — and
// stands there, so a script can return to neutral and wait. The rest stance is taken where the
// feet are (the frame that best fits them), so a foot already there stays and one elsewhere
// steps (the stance analyser's inserted steps, motion/stance.h); the rest of the body goes from
// its pose to rest by a Hermite (root and legs by a warp, as every transition moves them). The
// style's base motion is a prototype return to rest: its pace times the move unless `duration`
// says otherwise, as a proportional transition would (motion/transition_plan.h).
#include <algorithm>
#include <cmath>

#include "clip/composite.h"
#include "ik/joint_limits.h"
#include "ik/position_constraints.h"
#include "ik/solver.h"
#include "motion/base_motion_blend.h"
#include "motion/gesture.h"
#include "motion/models/models.h"
#include "motion/stance.h"
#include "motion/still_pose.h"
#include "motion/transition_plan.h"
#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "rest", "end"};
constexpr int kRest = 1, kEnd = 2;
// Each handle within this of its rest place at `rest`.
constexpr double kRestTolerance = 0.01;
// A foot further than this from its rest place steps (kept under the tolerance, so a foot left
// where it stands is still within it).
constexpr double kStepTolerance = 0.005;
// The inserted steps' durations (stance.h): the unhurried one, and the shortest.
constexpr double kStepSeconds = 0.4, kShortestStep = 0.25;
constexpr const char* kRestHandles[] = {"Head.eyes", "L_Hand.palm", "R_Hand.palm", "L_Foot.ball",
                                        "R_Foot.ball"};

MotionModelEntry make_entry();

Vec3 on_floor(const Vec3& p, double y) { return {p.x, y, p.z}; }

// The frame whose rest stance has one foot exactly where it stands — of the two, the one that
// leaves the root least to travel (the foot bearing the weight) — so that at most the other foot
// steps. (Were the frame between the feet, both would step, and the stance analyser's root,
// warped until the last strike, would move the first foot's landing off its place.)
ActorFrame rest_frame(const CharacterModel& m, const Pose& pose, double floor_y) {
  const std::vector<FootPlacement> real = measure_stance(m, pose);
  const std::vector<FootPlacement> rest = measure_stance(m, m.rest_pose());
  const Vec3 root = on_floor(pose.root, floor_y);
  ActorFrame best;
  double travel = INFINITY;
  for (size_t i = 0; i < real.size(); ++i) {
    ActorFrame f;
    f.facing = real[i].heading - rest[i].heading;
    const Vec3 centre = on_floor(0.5 * (real[i].ball + real[i].heel), floor_y);
    f.origin = centre - f.rotation() * on_floor(0.5 * (rest[i].ball + rest[i].heel), 0.0);
    f.origin.y = floor_y;
    const double d = glm::length(f.to_world(on_floor(m.rest_pose().root, 0.0)) - root);
    if (d < travel) {
      travel = d;
      best = f;
    }
  }
  return best;
}

// The rest pose as the clean-up can hold it. A straight knee or elbow sits on its limit, which
// the IK leaves by a margin wherever it solves the limb (ik/solver.h): the actor would sag
// 1.6 degrees at the knees a frame after arriving at rest (a pop). So the rest stance has those
// joints that margin inside, the feet put back on their rest places by the hips and ankles.
Pose held_rest_pose(const CharacterModel& m) {
  const Pose rest = m.rest_pose();
  std::vector<double> dofs(size_t(m.dof_count()));
  pose_to_dofs(m, rest, dofs);
  ik::leave_straight_limbs(m, {}, ik::SolverOptions{}.straight_limb_margin, dofs);
  Pose soft = rest;
  dofs_to_pose(m, dofs, soft);
  std::vector<ik::ConstraintPtr> feet;
  GroupSet legs = group_bit(root_group(m));
  for (const FootPlacement& p : measure_stance(m, rest)) {
    feet.push_back(std::make_shared<ik::NailConstraint>(ik::actor_point(m, ball_handle(m, p.foot)),
                                                        p.ball, 0));
    feet.push_back(std::make_shared<ik::NailConstraint>(ik::actor_point(m, heel_handle(m, p.foot)),
                                                        p.heel, 0));
    legs |= group_bit(m.bodypart(p.foot).group);
  }
  std::vector<char> live = ik::live_dofs(m, legs);
  for (int b = 0; b < m.bodypart_count(); ++b) {
    if (m.bodypart(b).joint.type == JointType::kHinge) live[size_t(m.first_dof(b))] = 0;
  }
  ik::IkActor a{&m, soft, &soft, live};
  ik::Solver().solve(std::span(&a, 1), feet);
  return a.pose;
}

Pose rest_pose_in(const CharacterModel& m, const ActorFrame& f) {
  Pose p = held_rest_pose(m);
  p.root = f.to_world(p.root);
  p.rotations[0] = f.rotation() * p.rotations[0];
  return p;
}

// How many feet stand away from their rest places in `f`.
int steps_needed(const CharacterModel& m, const Pose& pose, const ActorFrame& f) {
  const std::vector<FootPlacement> real = measure_stance(m, pose);
  const std::vector<FootPlacement> rest = measure_stance(m, rest_pose_in(m, f));
  int steps = 0;
  for (size_t i = 0; i < real.size(); ++i) {
    if (glm::length(real[i].ball - rest[i].ball) > kStepTolerance ||
        glm::length(real[i].heel - rest[i].heel) > kStepTolerance)
      ++steps;
  }
  return steps;
}

class Rest final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  ParameterValue model_default(const ParameterDecl& d, const ActionInputs& in) const override {
    const PreparedBaseMotion& b = in.style->base_motions().front();
    const std::vector<KeyTime>& k = b.source->key_times;
    ParameterValue v;
    if (d.name == "hold-duration") v.number = k[kEnd].seconds - k[kRest].seconds;
    if (d.name == "duration") v.number = paced_seconds(in, b);
    return v;
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;

 private:
  // The style's pace: its prototype's duration scaled per group by the distance to cover, as a
  // proportional transition is timed, and room for the steps at their unhurried length.
  static double paced_seconds(const ActionInputs& in, const PreparedBaseMotion& b) {
    const CharacterModel& m = *in.model;
    const std::vector<KeyTime>& k = b.source->key_times;
    const ActorFrame f = rest_frame(m, in.start.pose, in.start.frame.origin.y);
    const std::vector<double> limits = mass_speed_limits(m);
    DurationInputs d;
    d.model = &m;
    d.groups = m.all_groups();
    d.start = in.start.pose;
    d.end = rest_pose_in(m, f);
    b.clip->pose(k.front().seconds, d.proto_start);
    d.proto_start.root = f.to_world(d.proto_start.root);
    d.proto_start.rotations[0] = f.rotation() * d.proto_start.rotations[0];
    d.proto_seconds = k[kRest].seconds - k.front().seconds;
    d.limits = limits;
    d.fps = in.fps;
    TransitionMethods methods;
    methods.duration = TransitionDuration::kProportional;
    const double paced = transition_duration(d, methods).seconds;
    return std::max(paced, steps_needed(m, in.start.pose, f) * kStepSeconds);
  }
};

MotionModelOutput Rest::run(const ActionInputs& in, std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  MotionModelOutput out;
  const ActorFrame f = rest_frame(m, in.start.pose, in.start.frame.origin.y);
  double seconds = bound(params, "duration").value.number;
  const double shortest = steps_needed(m, in.start.pose, f) * kShortestStep;
  if (seconds < shortest) {
    out.reports.push_back("duration " + format_number(seconds) + " s is too short for the " +
                          "steps to the rest stance; lengthened to " + format_number(shortest) +
                          " s");
    seconds = shortest;
  }
  const double t0 = in.start.time;
  std::vector<KeyTime> times = in.style->base_motions().front().source->key_times;
  times[0].seconds = t0;
  times[kRest].seconds = t0 + seconds;
  times[kEnd].seconds = times[kRest].seconds + bound(params, "hold-duration").value.number;
  snap_to_frames(times, t0, in.fps);
  const TimeInterval whole{t0, times[kEnd].seconds};

  // The rest stance held, its footsteps fitted to where the feet stand (steps inserted), then
  // the way there from the actor's pose.
  const ClipPtr rest = place_in_frame(still_pose(m, held_rest_pose(m), whole), f);
  std::vector<FootPhase> phases;
  for (const FootPlacement& p : measure_stance(m, m.rest_pose()))
    phases.push_back({p.foot, FootState::kFlat, 0.0, double(kEnd)});
  StanceOptions options;
  options.tolerance = kStepTolerance;
  StanceFit fit = fit_stance(rest, times, phases, in.start.pose, options);
  TransitionSpec way;
  way.from = still_pose(m, in.start.pose, whole);
  way.to = fit.motion;
  way.interval = {t0, times[kRest].seconds};
  way.groups = m.all_groups();
  TransitionMethods hermite;
  hermite.geometry = TransitionGeometry::kPoseToPose;
  Pose fitted_start;
  fit.motion->pose(t0, fitted_start);
  way.shapes = transition_shapes(m, hermite, in.start.pose, fitted_start);
  std::vector<CompositeSegment> segments;
  segments.emplace_back(make_transition(std::move(way)), m.all_groups(), 0,
                        TimeInterval{t0, times[kRest].seconds});
  segments.emplace_back(fit.motion, m.all_groups(), 0,
                        TimeInterval{times[kRest].seconds, times[kEnd].seconds});
  out.motion = make_composite(m, std::move(segments));
  out.key_times = times;
  out.invariants = footstep_invariants(m, *out.motion, times, fit.phases, fit.overrides);
  out.reports.insert(out.reports.end(), fit.notes.begin(), fit.notes.end());
  const Pose at_rest = rest_pose_in(m, f);
  for (const char* name : kRestHandles) {
    const Handle& h = m.handle(name);
    ActionGoal goal;
    goal.name = std::string(name) + " at rest";
    goal.handle = {name, h.bodypart, h.point};
    goal.canonical = kRest;
    goal.target = handle_position(m, at_rest, h);
    goal.tolerance = kRestTolerance;
    out.goals.push_back(goal);
  }
  out.brackets = still_brackets(m, times, kRest, kEnd, in.fps);
  return out;
}

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "rest";
  e.summary = "go to the rest stance where the feet stand (stepping a foot that is elsewhere)";
  e.requirements.motion_model = "rest";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  ParameterDecl duration =
      declare("duration", ParameterType::kDuration, "s",
              "seconds from start to rest (free: the style's pace for the distance to cover)");
  duration.min = 0.1;
  duration.max = 10.0;
  ParameterDecl hold = declare("hold-duration", ParameterType::kDuration, "s",
                               "seconds standing at rest, from rest to end");
  hold.min = 0.0;
  hold.max = 600.0;
  e.parameters = {duration, hold};
  for (const char* name : kRestHandles) {
    e.goals.push_back({std::string(name) + " at rest", GoalKind::kPosition,
                       std::string(name) + " where the rest stance puts it", "rest",
                       kRestTolerance});
  }
  e.achieve_goal = "rest";
  e.release_goal = "end";
  e.align_key_time = "start";
  // The move is the action: a transition into it keeps the duration the model chose.
  e.transition_duration = TransitionDuration::kConstant;
  e.factory = [] { return std::unique_ptr<MotionModel>(new Rest()); };
  return e;
}

}  // namespace

MotionModelEntry rest_model() { return make_entry(); }

}  // namespace shaker::motion
