// catch (thesis 7.2, the sandbox's catch): a reach timed and placed to meet a flying body. The
// body's future comes from the world (WorldView::rigid_body at future times: the scene predicts
// its flight), never from a thrower's intent; the flight is searched, frame by frame, for the
// first point within a hand's reach (the box of its base motions' points) that the hand can get
// to in time (the blended reach, played at most kMaxSpeedup times as fast), and the reach is
// planned there with its `grasp` key-time at that instant. None: motion::ActionFailed.
#include <cmath>

#include "core/error.h"
#include "motion/action_failed.h"
#include "motion/models/models.h"
#include "motion/reach_motion.h"
#include "motion/target_parameter.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "grasp", "secure", "end"};
constexpr int kGrasp = 1;
// A reach may be played this much faster than its style to be in time.
constexpr double kMaxSpeedup = 1.5;

MotionModelEntry make_entry();

struct Intercept {
  Handedness hand = Handedness::kRight;
  double time = 0.0;
  Vec3 point{0.0};  // world
};

std::vector<Handedness> hands_of(const std::string& word) {
  if (word == "left") return {Handedness::kLeft};
  if (word == "right") return {Handedness::kRight};
  return {Handedness::kRight, Handedness::kLeft};
}

std::string box_text(const ReachBox& b) {
  return "x " + format_number(b.lo.x) + ".." + format_number(b.hi.x) + ", y " +
         format_number(b.lo.y) + ".." + format_number(b.hi.y) + ", z " + format_number(b.lo.z) +
         ".." + format_number(b.hi.z) + " m";
}

class Catch final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  void validate_model(const ActionInputs& in, std::vector<Finding>& f) const override {
    const ParameterSetting* object = nullptr;
    for (const ParameterSetting& s : in.settings) {
      if (s.name == "object") object = &s;
    }
    if (!object || object->value.target.kind != TargetRef::Kind::kRigidBody) {
      f.push_back({"object", "parameter 'object': expected body:NAME, the rigid body to catch"});
    } else if (std::optional<Finding> missing = missing_target(*object, in)) {
      f.push_back(std::move(*missing));
    }
  }

  ParameterValue model_default(const ParameterDecl& d, const ActionInputs&) const override {
    ParameterValue v;
    if (d.name == "object") v.target.kind = TargetRef::Kind::kRigidBody;
    if (d.name == "hand") v.word = "either";
    if (d.name == "hold-duration") v.number = 0.2;
    if (d.name == "look") v.flag = true;
    if (d.name == "horizon") v.number = 4.0;
    return v;
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;
};

// The first frame of the body's predicted flight at which a hand's reach holds it and the hand
// can be there; nullopt when no frame within the horizon has one.
std::optional<Intercept> first_intercept(const ActionInputs& in, const std::string& body,
                                         std::span<const Handedness> hands, double horizon) {
  const int frames = int(std::floor(horizon * in.fps + 1e-9));
  for (int k = 1; k <= frames; ++k) {
    const double t = in.start.time + k / in.fps;
    const std::optional<Vec3> at = in.world->rigid_body(body, t);
    if (!at) continue;
    const Vec3 local = in.start.frame.to_local(*at);
    for (Handedness hand : hands) {
      const std::vector<ReachCandidate> cs = reach_candidates(*in.style, hand);
      if (!reach_box(cs).contains(local)) continue;
      if (k / in.fps * kMaxSpeedup < reach_touch_seconds(cs, local)) continue;
      return Intercept{hand, t, *at};
    }
  }
  return std::nullopt;
}

// Why no catch: the reach, and how near the flight came to it.
std::string no_intercept(const ActionInputs& in, const std::string& body,
                         std::span<const Handedness> hands, double horizon) {
  const ReachBox box = reach_box(reach_candidates(*in.style, hands.front()));
  double nearest = 1e300, when = in.start.time;
  const int frames = int(std::floor(horizon * in.fps + 1e-9));
  for (int k = 1; k <= frames; ++k) {
    const double t = in.start.time + k / in.fps;
    const std::optional<Vec3> at = in.world->rigid_body(body, t);
    if (!at) continue;
    const Vec3 local = in.start.frame.to_local(*at);
    const double d = glm::length(local - box.clamp(local));
    if (d < nearest) nearest = d, when = t;
  }
  const char* hand = hands.front() == Handedness::kLeft ? "left" : "right";
  std::string msg = "body '" + body + "' comes within no hand's reach in time over the next " +
                    format_number(horizon) + " s of its flight (the " + hand + " hand reaches " +
                    box_text(box) + " in the actor's frame" +
                    (hands.size() > 1 ? ", the left its mirror" : "") + ", at most " +
                    format_number(kMaxSpeedup) + " times as fast as the style";
  if (nearest < 1e300) {
    msg += "; the flight passes " + format_number(nearest) +
           " m from it at t=" + format_number(when) + " s";
  }
  return msg + ")";
}

MotionModelOutput Catch::run(const ActionInputs& in, std::vector<BoundParameter> params) const {
  const std::string body = bound(params, "object").value.target.entity;
  const std::vector<Handedness> hands = hands_of(bound(params, "hand").value.word);
  const double horizon = bound(params, "horizon").value.number;
  const std::optional<Intercept> meet = first_intercept(in, body, hands, horizon);
  if (!meet) throw ActionFailed("catch", no_intercept(in, body, hands, horizon));
  ReachRequest r;
  r.hand = meet->hand;
  r.target = meet->point;
  r.hold = bound(params, "hold-duration").value.number;
  r.look = bound(params, "look").value.flag;
  r.touch_time = meet->time;
  r.goal_name = "palm-meets-body";
  MotionModelOutput out = reach_motion(in, reach_candidates(*in.style, meet->hand), r);
  GraspPlan g;
  g.time = out.key_times[kGrasp].seconds;
  g.hand = meet->hand == Handedness::kLeft ? "L_Hand.palm" : "R_Hand.palm";
  g.object = body;
  g.position = meet->point;
  out.grasp = g;
  return out;
}

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "catch";
  e.summary = "reach to meet a flying body where its predicted flight first comes within reach";
  e.requirements.motion_model = "catch";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  e.requirements.annotations = {{"target", AnnotationShape::kVector}};
  e.requirements.handedness = true;
  ParameterDecl object =
      declare("object", ParameterType::kTarget, "", "body:NAME, the flying rigid body to catch");
  // Only a body is taken (validate_model refuses a point); the box is the scene's extent.
  object.min_point = Vec3(-1000.0);
  object.max_point = Vec3(1000.0);
  object.policy = RangePolicy::kRefuse;
  ParameterDecl hand = declare("hand", ParameterType::kEnumeration, "",
                               "the catching hand; either: whichever can be there first");
  hand.choices = {"left", "right", "either"};
  ParameterDecl hold = declare("hold-duration", ParameterType::kDuration, "s",
                               "seconds the palm stays where it meets the body, grasp to secure");
  hold.min = 0.0;
  hold.max = 2.0;
  ParameterDecl look = declare("look", ParameterType::kBoolean, "",
                               "the eyes follow the hand (the style's gaze invariants)");
  ParameterDecl horizon = declare("horizon", ParameterType::kDuration, "s",
                                  "how far into the body's predicted flight to look for a catch");
  horizon.min = 0.1;
  horizon.max = 10.0;
  e.parameters = {object, hand, hold, look, horizon};
  e.goals = {{"palm-meets-body", GoalKind::kPosition,
              "the catching palm where the body is predicted to be, at grasp", "grasp",
              kReachPalmTolerance}};
  e.achieve_goal = "grasp";
  e.release_goal = "secure";
  e.align_key_time = "start";
  e.factory = [] { return std::unique_ptr<MotionModel>(new Catch()); };
  return e;
}

}  // namespace

MotionModelEntry catch_model() { return make_entry(); }

}  // namespace shaker::motion
