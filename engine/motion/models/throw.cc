// throw (thesis 7.2, the sandbox's throw): a captured throw whose hand, at the `release`
// key-time, moves with exactly the velocity of a ballistic path from where it lets go to the
// target. The body turns to face the target, the arm's motion is time-scaled so that the
// captured release speed becomes the planned one, and IK keys around the release put the hand
// on the planned straight line through the release point (motion/ballistic.h plans the launch,
// motion/hand_plans.h is what the physics loop reads to let the body go).
#include <cmath>

#include "clip/mirror.h"
#include "core/error.h"
#include "ik/position_constraints.h"
#include "motion/ballistic.h"
#include "motion/base_motion_blend.h"
#include "motion/gesture.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/target_parameter.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "windup", "release", "follow", "end"};
constexpr int kWindup = 1, kRelease = 2, kFollow = 3;
constexpr double kPalmTolerance = 0.01;
// The hand's velocity at release is its central difference over one step of the physics loop
// (240 Hz), the step over which the released body takes it.
constexpr double kVelocityStep = 1.0 / 480.0;
// Keys this far either side of the release pin the hand's velocity there (the inner pair) and
// over the final-cut's frames around it (the outer pair, one frame).
constexpr double kInnerKey = 1.0 / 480.0;
// Corrections of the inner keys until the release velocity is within this fraction.
constexpr int kVelocityPasses = 8;
constexpr double kVelocityTolerance = 0.0005;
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

// The actor's frame turned about its origin so that the captured release, played in it, sends
// the hand horizontally at the target (a few fixed-point passes: the release point is off the
// turning axis, so the direction to the target moves as the body turns).
ActorFrame facing_target(ActorFrame frame, const Vec3& p_cap, const Vec3& v_cap, const Vec3& to) {
  for (int pass = 0; pass < 4; ++pass) {
    const Vec3 p = frame.to_world(p_cap);
    const Vec3 v = frame.direction_to_world(v_cap);
    frame.facing =
        wrapped(frame.facing + std::atan2(to.x - p.x, to.z - p.z) - std::atan2(v.x, v.z));
  }
  return frame;
}

// The base motion's key-times from `start`, its arm's throw (windup to follow) played `rate`
// times faster.
std::vector<KeyTime> throw_times(const BaseMotion& b, double start, double rate, double fps) {
  std::vector<KeyTime> t = shifted_key_times(b, start);
  const double saved = (t[kFollow].seconds - t[kWindup].seconds) * (1.0 - 1.0 / rate);
  t[kRelease].seconds = t[kWindup].seconds + (t[kRelease].seconds - t[kWindup].seconds) / rate;
  for (size_t k = kFollow; k < t.size(); ++k) t[k].seconds -= saved;
  snap_to_frames(t, start, fps);
  return t;
}

// IK keys around the release: the palm on p0 + v (t - t_r) at t_r and ±inner, ±outer (the
// inner pair moved by `correction`, what the velocity still lacked), the feet on their plants.
std::vector<GoalKey> release_keys(const Clip& motion, const ik::ActorPoint& palm, double tr,
                                  std::span<const ik::ConstraintPtr> feet, const Vec3& p0,
                                  const Vec3& v, const Vec3& correction, double outer) {
  std::vector<GoalKey> keys;
  for (double dt : {-outer, -kInnerKey, 0.0, kInnerKey, outer}) {
    GoalKey key{tr + dt, {feet.begin(), feet.end()}};
    // Over the physics step of the release the head goes where the motion takes it; the outer
    // keys leave it free, or the arm could not make the planned line over a frame either side.
    if (std::abs(dt) != outer) {
      Pose p;
      motion.pose(tr + dt, p);
      for (ik::ConstraintPtr& c : hold_handles(motion.model(), p, kHead)) {
        key.constraints.push_back(std::move(c));
      }
    }
    const Vec3 shift = std::abs(dt) == kInnerKey ? correction * dt : Vec3(0.0);
    key.constraints.push_back(std::make_shared<ik::NailConstraint>(palm, p0 + v * dt + shift, 1));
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
  Vec3 release_point{0.0};
  BallisticLaunch launch;
};

// The captured throw turned towards `to`, its arm time-scaled to the planned speed, and the
// launch planned from the release point it really produces.
ThrowMotion throw_motion(const ActionInputs& in, Handedness hand, const Vec3& to, double arc) {
  const PreparedBaseMotion& base = in.style->base_motions().front();
  const BaseMotion& b = *base.source;
  const Handle& palm = in.model->handle(palm_of(hand));
  const bool mirrored = hand != performed_hand(b);
  const ClipPtr own = mirrored ? make_mirror(base.clip) : base.clip;
  const double tr = b.key_times[kRelease].seconds;
  const Vec3 p_cap = palm_at(*own, palm, tr);
  const Vec3 v_cap = palm_velocity(*own, palm, tr);
  ActionStart start = in.start;
  start.frame = facing_target(in.start.frame, p_cap, v_cap, to);
  const LaunchSpeeds speeds = style_speeds(b);
  const BallisticLaunch first = plan_launch(start.frame.to_world(p_cap), to, arc, speeds);
  const double rate = first.speed / glm::length(v_cap);
  ThrowMotion t;
  t.gesture = gesture_motion(*in.style, start, hand, throw_times(b, in.start.time, rate, in.fps));
  t.release_point = palm_at(*t.gesture.motion, palm, t.gesture.key_times[kRelease].seconds);
  t.launch = plan_launch(t.release_point, to, arc, speeds);
  return t;
}

// The motion warped so that the palm leaves p0 with velocity v at the release: the inner keys
// corrected until the measured velocity is within kVelocityTolerance.
GoalWarp deliver_velocity(const ClipPtr& motion, const CharacterModel& m, const std::string& palm,
                          std::span<const KeyTime> times,
                          std::span<const ActionInvariant> invariants, const Vec3& p0,
                          const Vec3& v, double fps) {
  const ik::ActorPoint point = ik::actor_point(m, palm);
  const Handle& handle = m.handle(palm);
  const double tr = times[kRelease].seconds;
  const double outer = std::min(
      {1.0 / fps, (tr - times[kWindup].seconds) / 2.0, (times[kFollow].seconds - tr) / 2.0});
  const double zeros[] = {times[kWindup].seconds, times[kFollow].seconds};
  const std::vector<ik::ConstraintPtr> feet = plant_nails(invariants, kRelease);
  Vec3 correction(0.0);
  GoalWarp w;
  for (int pass = 0; pass < kVelocityPasses; ++pass) {
    const std::vector<GoalKey> keys =
        release_keys(*motion, point, tr, feet, p0, v, correction, outer);
    w = warp_to_goals(motion, keys, zeros, m.all_groups(), fps);
    const Vec3 miss = v - palm_velocity(*w.clip, handle, tr);
    if (glm::length(miss) <= kVelocityTolerance * glm::length(v)) break;
    correction += miss;
  }
  return w;
}

MotionModelOutput Throw::run(const ActionInputs& in, std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  const Handedness hand = hand_of(bound(params, "hand").value.word);
  const std::string palm = palm_of(hand);
  const Vec3 to = *target_world(bound(params, "target").value.target, in, target_time(in));
  const ThrowMotion t = throw_motion(in, hand, to, bound(params, "arc").value.number);
  const std::vector<KeyTime>& times = t.gesture.key_times;
  MotionModelOutput out;
  out.invariants =
      footstep_invariants(m, *t.gesture.motion, times, t.gesture.phases, t.gesture.overrides);
  const GoalWarp warped = deliver_velocity(t.gesture.motion, m, palm, times, out.invariants,
                                           t.release_point, t.launch.velocity, in.fps);
  out.motion = warped.clip;
  out.key_times = times;
  out.reports = t.gesture.notes;
  if (t.launch.report) out.reports.push_back(*t.launch.report);
  if (!warped.solved) out.reports.push_back("the IK did not meet every goal at its key");
  const Handle& h = m.handle(palm);
  ActionGoal goal;
  goal.name = "release-point";
  goal.handle = {palm, h.bodypart, h.point};
  goal.canonical = kRelease;
  goal.target = t.release_point;
  goal.tolerance = kPalmTolerance;
  out.goals.push_back(goal);
  // The frames either side of the release keep the rough-cut's poses, so that the final-cut's
  // frames carry the planned velocity too.
  const double tr = times[kRelease].seconds, frame = 1.0 / in.fps;
  out.brackets = {{kRelease - frame / (tr - times[kWindup].seconds), m.all_groups()},
                  {double(kRelease), m.all_groups()},
                  {kRelease + frame / (times[kFollow].seconds - tr), m.all_groups()}};
  ReleasePlan plan;
  plan.time = tr;
  plan.hand = palm;
  plan.object = bound(params, "object").value.target.entity;
  plan.position = t.release_point;
  plan.velocity = t.launch.velocity;
  plan.target = to;
  plan.flight_time = t.launch.flight_time;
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
