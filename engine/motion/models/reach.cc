// reach (thesis 5.3.2.1-5.3.2.2, appendix B): the palm of either hand touches a point, from a
// lattice of base motions each annotated with the point its palm touches at `touch`. The
// base motions' weights come from scattered-data interpolation over those points (the other
// hand's base motions mirrored), the blend is deformed by IK at touch and release so that the
// palm meets the target exactly, and the palm stays on it between the two.
#include "core/error.h"
#include "motion/models/models.h"
#include "motion/reach_motion.h"
#include "motion/target_parameter.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "touch", "release", "end"};
constexpr int kTouch = 1, kRelease = 2;
// Palm within this of the target at touch (issue 9's goal).
constexpr double kPalmTolerance = kReachPalmTolerance;

MotionModelEntry make_entry();

Handedness hand_of(const std::string& word) {
  return word == "left" ? Handedness::kLeft : Handedness::kRight;
}

Vec3 annotated_target(const BaseMotion& b) {
  const Annotation* a = b.find_annotation("target");
  return {a->values[0], a->values[1], a->values[2]};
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
Vec3 clamp_to_hand(const ReachBox& box, const Vec3& local, std::vector<std::string>& reports,
                   const std::string& hand) {
  const Vec3 clamped = box.clamp(local);
  if (clamped != local) {
    reports.push_back("target " + format_number(local.x) + "," + format_number(local.y) + "," +
                      format_number(local.z) + " is beyond the " + hand +
                      " hand's reach in this style (x " + format_number(box.lo.x) + ".." +
                      format_number(box.hi.x) + ", y " + format_number(box.lo.y) + ".." +
                      format_number(box.hi.y) + ", z " + format_number(box.lo.z) + ".." +
                      format_number(box.hi.z) + " m); clamped to " + format_number(clamped.x) +
                      "," + format_number(clamped.y) + "," + format_number(clamped.z));
  }
  return clamped;
}

MotionModelOutput Reach::run(const ActionInputs& given, std::vector<BoundParameter> params) const {
  const ActionInputs in = standing_inputs(given);
  const std::string hand_word = bound(params, "hand").value.word;
  const Handedness hand = hand_of(hand_word);
  const std::vector<ReachCandidate> cs = reach_candidates(*in.style, hand);
  const Vec3 requested = in.start.frame.to_local(
      *target_world(bound(params, "target").value.target, in, target_time(in)));
  std::vector<std::string> reports;
  const Vec3 local = clamp_to_hand(reach_box(cs), requested, reports, hand_word);
  ReachRequest r;
  r.hand = hand;
  r.target = in.start.frame.to_world(local);
  r.hold = bound(params, "hold-duration").value.number;
  r.look = bound(params, "look").value.flag;
  MotionModelOutput out = reach_motion(in, cs, r);
  out.reports.insert(out.reports.begin(), reports.begin(), reports.end());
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
