// throw (thesis 7.2, the sandbox's throw): a captured throw whose hand, at the `release`
// key-time, moves with exactly the velocity of a ballistic path from where it lets go to the
// target. The body turns to face the target, the arm's motion is time-scaled so that the
// captured release speed becomes the planned one, and IK keys around the release put the hand
// on the planned straight line through the release point (motion/ballistic.h plans the launch,
// motion/hand_plans.h is what the physics loop reads to let the body go).
#include <cmath>

#include "clip/mirror.h"
#include "clip/recorder.h"
#include "core/error.h"
#include "ik/position_constraints.h"
#include "motion/ballistic.h"
#include "motion/base_motion_blend.h"
#include "motion/gesture.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/models/walk_plants.h"
#include "motion/target_parameter.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "windup", "release", "follow", "end"};
constexpr int kWindup = 1, kRelease = 2, kFollow = 3;
constexpr double kPalmTolerance = 0.01;
// The captured release velocity: the palm's central difference over one 240 Hz step. What the
// body takes is the final-cut's (final_cut_velocity).
constexpr double kVelocityStep = 1.0 / 480.0;
// The physics loop's release differences the final-cut over this many seconds either side of
// the release (physics/connections.cc): well inside a frame, the final-cut's own velocity there.
constexpr double kReleaseDifference = 1e-4;
// Corrections of the keyed frames until the final-cut's release velocity is within this fraction.
constexpr int kVelocityPasses = 16;
constexpr double kVelocityTolerance = 0.0005;
// The released body flies in steps of this (motion/ballistic.h's stepped_launch).
constexpr double kStep = 1.0 / kSandboxStepHz;
constexpr std::string_view kHead[] = {"Head.eyes"};

MotionModelEntry make_entry();

Handedness hand_of(const std::string& word) {
  return word == "left" ? Handedness::kLeft : Handedness::kRight;
}

std::string palm_of(Handedness hand) {
  return hand == Handedness::kLeft ? "L_Hand.palm" : "R_Hand.palm";
}

Vec3 palm_at(const Clip& clip, const Handle& palm, double t) {
  Pose p;
  clip.pose(t, p);
  return handle_position(clip.model(), p, palm);
}

Vec3 palm_velocity(const Clip& clip, const Handle& palm, double t) {
  return (palm_at(clip, palm, t + kVelocityStep) - palm_at(clip, palm, t - kVelocityStep)) /
         (2.0 * kVelocityStep);
}

LaunchSpeeds style_speeds(const BaseMotion& b) {
  return {b.find_annotation("speed-min")->values[0], b.find_annotation("speed-max")->values[0]};
}

double wrapped(double a) { return std::remainder(a, 2.0 * kPi); }

// The actor's frame over its feet (motion/stance.h), turned about its origin so that the
// captured release, played in it, sends the hand horizontally at the target. The throw has no
// room for steps, so the feet stay where they stand, and a frame under the root would put the
// whole throw behind them after a crouch (the hips back over the heels). A few fixed-point
// passes: the release point is off the turning axis, so the direction to the target moves as
// the body turns.
ActorFrame facing_target(const CharacterModel& m, const ActionStart& start, const Vec3& p_cap,
                         const Vec3& v_cap, const Vec3& to) {
  ActorFrame frame =
      frame_over_feet(m, start.pose, stance_facing(m, start.pose), start.frame.origin.y);
  for (int pass = 0; pass < 4; ++pass) {
    const Vec3 p = frame.to_world(p_cap);
    const Vec3 v = frame.direction_to_world(v_cap);
    frame.facing =
        wrapped(frame.facing + std::atan2(to.x - p.x, to.z - p.z) - std::atan2(v.x, v.z));
  }
  return frame;
}

// The base motion's key-times from `start`, its arm's throw (windup to follow) played `rate`
// times faster. The release falls midway between two frames of the final-cut: there the
// final-cut's slerp moves the hand smoothly (at a frame its velocity jumps from one arc to the
// next), and the frames either side lie half a frame from it, within the arm's reach.
std::vector<KeyTime> throw_times(const BaseMotion& b, double start, double rate, double fps) {
  std::vector<KeyTime> t = shifted_key_times(b, start);
  const double saved = (t[kFollow].seconds - t[kWindup].seconds) * (1.0 - 1.0 / rate);
  t[kRelease].seconds = t[kWindup].seconds + (t[kRelease].seconds - t[kWindup].seconds) / rate;
  for (size_t k = kFollow; k < t.size(); ++k) t[k].seconds -= saved;
  snap_to_frames(t, start, fps);
  t[kRelease].seconds += 0.5 / fps;
  return t;
}

// The palm at the release t (midway between two frames) as the final-cut has it: the clip's
// frames either side slerped joint by joint as the final-cut is (clip/sampled_primitive.h), its
// velocity differenced as the physics loop's release does. The palm arcs between frames: its
// velocity is not the chord's, nor its position the keys' midpoint.
struct CutRelease {
  Vec3 position{0.0};
  Vec3 velocity{0.0};
};

CutRelease final_cut_release(const Clip& clip, const Handle& palm, double t, double fps) {
  FrameRecorder recorder(clip.model(), fps, t - 0.5 / fps, 2, clip.model().all_groups());
  recorder.record_clip(clip);
  const std::shared_ptr<const SampledPrimitive> frames = recorder.finish();
  const double at = frames->frame_time(0) + 0.5 / fps;
  return {palm_at(*frames, palm, at), (palm_at(*frames, palm, at + kReleaseDifference) -
                                       palm_at(*frames, palm, at - kReleaseDifference)) /
                                          (2.0 * kReleaseDifference)};
}

// Every invariant active at t as the clean-up enforces it (motion/invariant.h's bridge): the
// feet's nails and their flat orientation. Keyed with all of them, the frames about the release
// are ones the clean-up leaves as they are.
std::vector<ik::ConstraintPtr> invariants_at(const CharacterModel& m,
                                             std::span<const ActionInvariant> invariants,
                                             std::span<const KeyTime> times, const ClipPtr& motion,
                                             double t) {
  std::vector<ik::ConstraintPtr> out;
  for (const ik::TimedConstraint& c : to_timed_constraints(m, invariants, times, 0, motion))
    if (c.active.start <= t && t <= c.active.end) out.push_back(c.constraint);
  return out;
}

// IK keys at the frames either side of the release (t_r -+ half): the palm on p0 + chord (t -
// t_r), the feet on their plants, the head where the motion has it.
std::vector<GoalKey> release_keys(const Clip& motion, const ik::ActorPoint& palm, double tr,
                                  std::span<const ik::ConstraintPtr> feet, const Vec3& p0,
                                  const Vec3& chord, double half) {
  std::vector<GoalKey> keys;
  for (double dt : {-half, half}) {
    GoalKey key{tr + dt, {feet.begin(), feet.end()}};
    Pose p;
    motion.pose(tr + dt, p);
    for (ik::ConstraintPtr& c : hold_handles(motion.model(), p, kHead)) {
      key.constraints.push_back(std::move(c));
    }
    key.constraints.push_back(std::make_shared<ik::NailConstraint>(palm, p0 + chord * dt, 1));
    keys.push_back(std::move(key));
  }
  return keys;
}

class Throw final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  void validate_model(const ActionInputs& in, std::vector<Finding>& f) const override {
    for (const ParameterSetting& s : in.settings) {
      if (s.name == "object" && s.value.target.kind != TargetRef::Kind::kRigidBody) {
        f.push_back({s.name, "parameter 'object': expected body:NAME, the rigid body thrown"});
        continue;
      }
      if (s.name != "target" && s.name != "object") continue;
      const Vec3& p = s.value.target.point;
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) {
        f.push_back({s.name, "parameter 'target': expected a finite point"});
      } else if (std::optional<Finding> missing = missing_target(s, in)) {
        f.push_back(std::move(*missing));
      }
    }
  }

  ParameterValue model_default(const ParameterDecl& d, const ActionInputs& in) const override {
    ParameterValue v;
    if (d.name == "target") v.target.point = {0.0, 0.0, 6.0};
    if (d.name == "arc") v.number = 0.5;
    if (d.name == "hand") {
      v.word = performed_hand(*in.style->base_motions().front().source) == Handedness::kLeft
                   ? "left"
                   : "right";
    }
    if (d.name == "object") v.target.kind = TargetRef::Kind::kRigidBody;
    return v;
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;
};

struct ThrowMotion {
  GestureMotion gesture;
  std::vector<ActionInvariant> plants;  // the feet where they stand, the stance analyser's
  Vec3 release_point{0.0};
  BallisticLaunch launch;
};

// The captured throw played in `frame`, its arm `rate` times as fast, its feet keyed onto the
// plants where they stand. Turned towards the target over feet that stay put, the captured legs
// stand up to 50 degrees off the plants: left to the clean-up's per-frame IK alone, so large a
// correction flips the knees between solutions from one frame to the next (a one-frame pop).
void play_on_feet(const ActionInputs& in, Handedness hand, const ActorFrame& frame, double rate,
                  ThrowMotion& t) {
  const BaseMotion& b = *in.style->base_motions().front().source;
  ActionStart start = in.start;
  start.frame = frame;
  t.gesture = gesture_motion(*in.style, start, hand, throw_times(b, in.start.time, rate, in.fps));
  const GestureMotion& g = t.gesture;
  t.plants = footstep_invariants(*in.model, *g.motion, g.key_times, g.phases, g.overrides);
  t.gesture.motion =
      onto_plants(*in.model, g.motion, t.plants, g.key_times, PlantKeying::kBothLegs);
}

// The captured throw turned towards `to`, its arm time-scaled to the planned speed, and the
// launch planned from the release point it really produces. The feet's keys turn the hips back
// towards the feet a little: the frame is turned again by what that takes off the aim.
ThrowMotion throw_motion(const ActionInputs& in, Handedness hand, const Vec3& to, double arc) {
  const PreparedBaseMotion& base = in.style->base_motions().front();
  const BaseMotion& b = *base.source;
  const Handle& palm = in.model->handle(palm_of(hand));
  const bool mirrored = hand != performed_hand(b);
  const ClipPtr own = mirrored ? make_mirror(base.clip) : base.clip;
  const double tr = b.key_times[kRelease].seconds;
  const Vec3 p_cap = palm_at(*own, palm, tr);
  const Vec3 v_cap = palm_velocity(*own, palm, tr);
  ActorFrame frame = facing_target(*in.model, in.start, p_cap, v_cap, to);
  const LaunchSpeeds speeds = style_speeds(b);
  const BallisticLaunch first = plan_launch(frame.to_world(p_cap), to, arc, speeds);
  const double rate = first.speed / glm::length(v_cap);
  ThrowMotion t;
  play_on_feet(in, hand, frame, rate, t);
  const double at = t.gesture.key_times[kRelease].seconds;
  const Vec3 p = palm_at(*t.gesture.motion, palm, at);
  const Vec3 v = palm_velocity(*t.gesture.motion, palm, at);
  frame.facing = wrapped(frame.facing + std::atan2(to.x - p.x, to.z - p.z) - std::atan2(v.x, v.z));
  play_on_feet(in, hand, frame, rate, t);
  t.release_point = palm_at(*t.gesture.motion, palm, at);
  t.launch = plan_launch(t.release_point, to, arc, speeds);
  return t;
}

struct Delivered {
  GoalWarp warp;
  CutRelease release;      // the final-cut's palm at the release
  BallisticLaunch launch;  // planned from release.position
};

// The motion warped so that the final-cut's palm leaves with the launch planned from where it
// really is at the release: the chord keyed over the frames either side corrected (and the
// launch planned again) until the final-cut's velocity is the launch's within
// kVelocityTolerance (the palm's arc between frames is faster than the chord).
Delivered deliver_velocity(const ThrowMotion& t, const CharacterModel& m, const std::string& palm,
                           std::span<const ActionInvariant> invariants, const Vec3& to, double arc,
                           const LaunchSpeeds& speeds, double fps) {
  const ClipPtr& motion = t.gesture.motion;
  const std::vector<KeyTime>& times = t.gesture.key_times;
  const ik::ActorPoint point = ik::actor_point(m, palm);
  const Handle& handle = m.handle(palm);
  const double tr = times[kRelease].seconds;
  const double half = std::min(
      {0.5 / fps, (tr - times[kWindup].seconds) / 2.0, (times[kFollow].seconds - tr) / 2.0});
  const double zeros[] = {times[kWindup].seconds, times[kFollow].seconds};
  const std::vector<ik::ConstraintPtr> feet = invariants_at(m, invariants, times, motion, tr);
  // The IK's redundancy makes the velocity a rough function of the chord: the best pass is
  // kept, and a step that made things worse is taken again at half the gain.
  Delivered best;
  double best_miss = 0.0, gain = 1.0;
  Vec3 chord = t.launch.velocity, best_chord = chord, best_step{0.0};
  for (int pass = 0; pass < kVelocityPasses; ++pass) {
    Delivered d;
    d.warp =
        warp_to_goals(motion, release_keys(*motion, point, tr, feet, t.release_point, chord, half),
                      zeros, m.all_groups(), fps);
    d.release = final_cut_release(*d.warp.clip, handle, tr, fps);
    d.launch = plan_launch(d.release.position, to, arc, speeds);
    const Vec3 miss = stepped_launch(d.launch.velocity, kStep) - d.release.velocity;
    const double size = glm::length(miss) / d.launch.speed;
    if (pass == 0 || size < best_miss) {
      // The arc's gain over the chord, taken as a scale: a Newton step on the speed.
      best_step = miss * (glm::length(chord) / std::max(glm::length(d.release.velocity), 1e-6));
      best_chord = chord;
      best = std::move(d);
      best_miss = size;
      gain = 1.0;
    } else {
      gain *= 0.5;
    }
    if (best_miss <= kVelocityTolerance) break;
    chord = best_chord + gain * best_step;
  }
  return best;
}

MotionModelOutput Throw::run(const ActionInputs& in, std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  const Handedness hand = hand_of(bound(params, "hand").value.word);
  const std::string palm = palm_of(hand);
  const Vec3 target = *target_world(bound(params, "target").value.target, in, target_time(in));
  // The body's lowest point is aimed at the target, its centre as far above: where it lands it
  // touches there first.
  const std::string object = bound(params, "object").value.target.entity;
  const std::optional<double> below = in.world ? in.world->rigid_body_below(object) : std::nullopt;
  const Vec3 to = target + Vec3(0.0, below.value_or(0.0), 0.0);
  const ThrowMotion t = throw_motion(in, hand, to, bound(params, "arc").value.number);
  const std::vector<KeyTime>& times = t.gesture.key_times;
  MotionModelOutput out;
  out.invariants = t.plants;
  const double arc = bound(params, "arc").value.number;
  const Delivered d =
      deliver_velocity(t, m, palm, out.invariants, to, arc,
                       style_speeds(*in.style->base_motions().front().source), in.fps);
  out.motion = d.warp.clip;
  out.key_times = times;
  out.reports = t.gesture.notes;
  if (d.launch.report) out.reports.push_back(*d.launch.report);
  if (!d.warp.solved) out.reports.push_back("the IK did not meet every goal at its key");
  // The frames either side of the release keep the rough-cut's poses, so that the final-cut's
  // slerp between them is the one planned; quality measures goals at frames, so the
  // release-point goal is the palm at the frame before the release, where it was keyed.
  const double tr = times[kRelease].seconds, half = 0.5 / in.fps;
  const double before = kRelease - half / (tr - times[kWindup].seconds);
  out.brackets = {{before, m.all_groups()},
                  {kRelease + half / (times[kFollow].seconds - tr), m.all_groups()}};
  const Handle& h = m.handle(palm);
  ActionGoal goal;
  goal.name = "release-point";
  goal.handle = {palm, h.bodypart, h.point};
  goal.canonical = before;
  goal.target = palm_at(*d.warp.clip, h, tr - half);
  goal.tolerance = kPalmTolerance;
  out.goals.push_back(goal);
  ReleasePlan plan;
  plan.time = tr;
  plan.hand = palm;
  plan.object = object;
  plan.position = d.release.position;
  plan.velocity = stepped_launch(d.launch.velocity, kStep);
  plan.target = target;
  plan.flight_time = d.launch.flight_time;
  out.release = plan;
  return out;
}

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "throw";
  e.summary = "throw a held body on a ballistic arc to a target, with either hand";
  e.requirements.motion_model = "throw";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  e.requirements.annotations = {{"speed-min", AnnotationShape::kScalar},
                                {"speed-max", AnnotationShape::kScalar}};
  e.requirements.handedness = true;
  ParameterDecl target = declare("target", ParameterType::kTarget, "m",
                                 "where the body lands (actor frame), ACTOR:HANDLE or body:NAME");
  target.min_point = {-30.0, -5.0, -30.0};
  target.max_point = {30.0, 10.0, 30.0};
  target.policy = RangePolicy::kRefuse;
  ParameterDecl arc = declare("arc", ParameterType::kScalar, "",
                              "0 the fastest (flattest) arc the style's speeds allow, 0.5 the "
                              "slowest throw, 1 the highest");
  arc.min = 0.0;
  arc.max = 1.0;
  ParameterDecl hand = declare("hand", ParameterType::kEnumeration, "",
                               "the throwing hand; the other mirrors the style");
  hand.choices = {"left", "right"};
  ParameterDecl object = declare("object", ParameterType::kTarget, "",
                                 "body:NAME, the rigid body thrown (the physics loop releases it)");
  // Only a body is taken (validate_model refuses a point); the box is the scene's extent.
  object.min_point = Vec3(-1000.0);
  object.max_point = Vec3(1000.0);
  object.policy = RangePolicy::kRefuse;
  e.parameters = {target, arc, hand, object};
  e.goals = {{"release-point", GoalKind::kPosition,
              "the throwing palm where the motion releases, at release", "release",
              kPalmTolerance}};
  e.achieve_goal = "windup";
  e.release_goal = "follow";
  e.align_key_time = "start";
  e.factory = [] { return std::unique_ptr<MotionModel>(new Throw()); };
  return e;
}

}  // namespace

MotionModelEntry throw_model() { return make_entry(); }

}  // namespace shaker::motion
