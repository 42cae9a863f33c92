// reach (thesis 5.3.2.1-5.3.2.2, appendix B): the palm of either hand touches a point, from a
// lattice of base motions each annotated with the point its palm touches at `touch`. The
// base motions' weights come from scattered-data interpolation over those points (the other
// hand's base motions mirrored), the blend is deformed by IK at touch and release so that the
// palm meets the target exactly, and the palm stays on it between the two.
#include <algorithm>

#include "clip/mirror.h"
#include "core/error.h"
#include "ik/position_constraints.h"
#include "motion/base_motion_blend.h"
#include "motion/base_motion_weights.h"
#include "motion/gesture.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/stance.h"
#include "motion/style_invariants.h"
#include "motion/target_parameter.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "touch", "release", "end"};
constexpr int kTouch = 1, kRelease = 2;
// Palm within this of the target at touch (issue 9's goal).
constexpr double kPalmTolerance = 0.01;
// How far beyond its base motions' points a hand's target may go before it is clamped.
constexpr double kReachMargin = 0.05;
constexpr std::string_view kFeet[] = {"L_Foot.heel", "L_Foot.ball", "R_Foot.heel", "R_Foot.ball"};

MotionModelEntry make_entry();

Handedness hand_of(const std::string& word) {
  return word == "left" ? Handedness::kLeft : Handedness::kRight;
}

Vec3 annotated_target(const BaseMotion& b) {
  const Annotation* a = b.find_annotation("target");
  return {a->values[0], a->values[1], a->values[2]};
}

// The base motions as the given hand performs them: the other hand's mirrored.
struct Candidate {
  Vec3 point;  // actor frame
  ClipPtr clip;
  const BaseMotion* source = nullptr;
  bool mirrored = false;
};

std::vector<Candidate> candidates(const PreparedStyle& style, Handedness hand) {
  std::vector<Candidate> out;
  for (const PreparedBaseMotion& pb : style.base_motions()) {
    Candidate c{annotated_target(*pb.source), pb.clip, pb.source, false};
    if (performed_hand(*pb.source) != hand) {
      c.point.x = -c.point.x;
      c.clip = make_mirror(pb.clip);
      c.mirrored = true;
    }
    out.push_back(std::move(c));
  }
  return out;
}

class Reach final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  void validate_model(const ActionInputs& in, std::vector<Finding>& f) const override {
    for (const ParameterSetting& s : in.settings) {
      if (s.name != "target") continue;
      if (std::optional<Finding> missing = missing_target(s, in)) f.push_back(std::move(*missing));
    }
  }

  ParameterValue model_default(const ParameterDecl& d, const ActionInputs& in) const override {
    const std::vector<PreparedBaseMotion>& bms = in.style->base_motions();
    ParameterValue v;
    if (d.name == "target") {
      v.target.point = annotated_target(*bms.front().source);
    } else if (d.name == "hand") {
      v.word = default_target_local(in).x >= 0.0 ? "left" : "right";
    } else if (d.name == "hold-duration") {
      double sum = 0.0;
      for (const PreparedBaseMotion& b : bms) {
        sum += b.source->key_times[kRelease].seconds - b.source->key_times[kTouch].seconds;
      }
      v.number = sum / double(bms.size());
    } else if (d.name == "look") {
      v.flag = true;
    }
    return v;
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;

 private:
  // The target as the hand default sees it: explicit, else the style's, else the first base
  // motion's point.
  Vec3 default_target_local(const ActionInputs& in) const {
    for (const ParameterSetting& s : in.settings) {
      if (s.name != "target") continue;
      const std::optional<Vec3> w = target_world(s.value.target, in, target_time(in));
      if (w) return in.start.frame.to_local(*w);
    }
    if (const ParameterDefault* d = in.style->find_default("target")) {
      return value_from_default(*find_decl(entry().parameters, "target"), *d).target.point;
    }
    return annotated_target(*in.style->base_motions().front().source);
  }
};

// The target clamped to the box of the hand's own base motions (plus a margin): beyond it the
// blend would extrapolate and the IK would pull the body off balance.
Vec3 clamp_to_hand(const std::vector<Candidate>& cs, const Vec3& local,
                   std::vector<std::string>& reports, const std::string& hand) {
  Vec3 lo(1e9), hi(-1e9);
  for (const Candidate& c : cs) {
    lo = glm::min(lo, c.point);
    hi = glm::max(hi, c.point);
  }
  const Vec3 clamped = glm::clamp(local, lo - kReachMargin, hi + kReachMargin);
  if (clamped != local) {
    reports.push_back(
        "target " + format_number(local.x) + "," + format_number(local.y) + "," +
        format_number(local.z) + " is beyond the " + hand + " hand's reach in this style (x " +
        format_number(lo.x - kReachMargin) + ".." + format_number(hi.x + kReachMargin) + ", y " +
        format_number(lo.y - kReachMargin) + ".." + format_number(hi.y + kReachMargin) + ", z " +
        format_number(lo.z - kReachMargin) + ".." + format_number(hi.z + kReachMargin) +
        " m); clamped to " + format_number(clamped.x) + "," + format_number(clamped.y) + "," +
        format_number(clamped.z));
  }
  return clamped;
}

MotionModelOutput Reach::run(const ActionInputs& in, std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  MotionModelOutput out;
  const std::string hand_word = bound(params, "hand").value.word;
  const Handedness hand = hand_of(hand_word);
  const std::vector<Candidate> cs = candidates(*in.style, hand);
  const Vec3 requested = in.start.frame.to_local(
      *target_world(bound(params, "target").value.target, in, target_time(in)));
  const Vec3 local = clamp_to_hand(cs, requested, out.reports, hand_word);
  const Vec3 target = in.start.frame.to_world(local);

  std::vector<Vec3> points;
  for (const Candidate& c : cs) points.push_back(c.point);
  std::vector<WeightedClip> inputs;
  for (const MotionWeight& w : scattered_weights(points, local)) {
    inputs.push_back({cs[w.index].clip, cs[w.index].source->key_times, w.weight});
  }
  const Candidate& dominant = cs[scattered_weights(points, local).front().index];
  std::vector<KeyTime> times = blend_key_times(inputs, in.start.time);
  const double stretch = bound(params, "hold-duration").value.number -
                         (times[kRelease].seconds - times[kTouch].seconds);
  for (size_t k = kRelease; k < times.size(); ++k) times[k].seconds += stretch;
  snap_to_frames(times, in.start.time, in.fps);
  const BlendedMotion blended = blend_base_motions(inputs, times);
  std::vector<FootPhase> phases = foot_phases(*dominant.source);
  if (dominant.mirrored) phases = mirror_phases(m, phases);
  StanceFit stance =
      fit_stance(place_in_frame(blended.clip, in.start.frame), times, phases, in.start.pose);
  const ClipPtr placed = stance.motion;
  out.reports.insert(out.reports.end(), stance.notes.begin(), stance.notes.end());

  const std::string palm = hand == Handedness::kLeft ? "L_Hand.palm" : "R_Hand.palm";
  const ik::ActorPoint palm_point = ik::actor_point(m, palm);
  std::vector<GoalKey> keys;
  for (int k : {kTouch, kRelease}) {
    if (k == kRelease && times[kRelease].seconds == times[kTouch].seconds) break;
    Pose p;
    placed->pose(times[k].seconds, p);
    GoalKey key{times[k].seconds, hold_handles(m, p, kFeet)};
    key.constraints.push_back(std::make_shared<ik::NailConstraint>(palm_point, target, 1));
    keys.push_back(std::move(key));
  }
  const double zeros[] = {times.front().seconds, times.back().seconds};
  const GoalWarp warped = warp_to_goals(placed, keys, zeros, m.all_groups());

  out.motion = warped.clip;
  out.key_times = times;
  out.invariants = footstep_invariants(m, *out.motion, times, stance.phases, stance.overrides);
  ActionInvariant contact;
  contact.name = palm + " on target";
  contact.kind = InvariantKind::kNail;
  contact.handle = {palm, palm_point.bodypart, palm_point.local};
  contact.point = target;
  contact.from = kTouch;
  contact.to = kRelease;
  contact.priority = 1;
  out.invariants.push_back(contact);
  if (bound(params, "look").value.flag) {
    const bool mirrored = performed_hand(*in.style->base_motions().front().source) != hand;
    for (ActionInvariant& inv :
         style_invariants(m, in.style->style(), *out.motion, times, mirrored)) {
      out.invariants.push_back(std::move(inv));
    }
  }
  ActionGoal goal;
  goal.name = "palm";
  goal.handle = contact.handle;
  goal.canonical = kTouch;
  goal.target = target;
  goal.tolerance = kPalmTolerance;
  out.goals.push_back(goal);
  // The touch is bracketed; the release needs no bracket of its own: the contact's
  // deactivation keys it, with the invariants still active there (a bracket on the frame after
  // would key the pose without them).
  out.brackets = {{double(kTouch), m.all_groups()}};
  if (!warped.solved) out.reports.push_back("the IK did not meet every goal at its key");
  return out;
}

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "reach";
  e.summary = "touch a point with the palm of either hand, and hold it there";
  e.requirements.motion_model = "reach";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  e.requirements.annotations = {{"target", AnnotationShape::kVector}};
  e.requirements.handedness = true;
  ParameterDecl target =
      declare("target", ParameterType::kTarget, "m",
              "the point the palm touches (actor frame), ACTOR:HANDLE or body:NAME");
  target.min_point = {-0.9, 0.0, -0.2};
  target.max_point = {0.9, 2.3, 1.0};
  ParameterDecl hand = declare("hand", ParameterType::kEnumeration, "",
                               "the reaching hand; by default the one on the target's side");
  hand.choices = {"left", "right"};
  ParameterDecl hold = declare("hold-duration", ParameterType::kDuration, "s",
                               "seconds the palm stays on the target, from touch to release");
  hold.min = 0.0;
  hold.max = 10.0;
  ParameterDecl look = declare("look", ParameterType::kBoolean, "",
                               "the eyes follow the hand (the style's gaze invariants)");
  e.parameters = {target, hand, hold, look};
  e.goals = {
      {"palm", GoalKind::kPosition, "the reaching palm on the target", "touch", kPalmTolerance}};
  e.achieve_goal = "touch";
  e.release_goal = "release";
  e.align_key_time = "start";
  e.factory = [] { return std::unique_ptr<MotionModel>(new Reach()); };
  return e;
}

}  // namespace

MotionModelEntry reach_model() { return make_entry(); }

}  // namespace shaker::motion
