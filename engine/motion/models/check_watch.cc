// check-watch (thesis appendix B, a gesture): the actor raises a forearm in front of the chest,
// turns the wrist so the watch face comes up, looks at it, holds, and lowers the arm. One base
// motion per style; the hand mirrors it, hold-duration stretches the hold between look and
// lower, and the style's gaze invariant keeps the eyes on the watch while it is held.
#include <algorithm>

#include "motion/base_motion_blend.h"
#include "motion/gesture.h"
#include "motion/models/models.h"
#include "motion/style_invariants.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "raise", "look", "lower", "end"};
constexpr int kLook = 2, kLower = 3, kEnd = 4;

MotionModelEntry make_entry();

Handedness hand_of(const std::string& word) {
  return word == "left" ? Handedness::kLeft : Handedness::kRight;
}

class CheckWatch final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  ParameterValue model_default(const ParameterDecl& d, const ActionInputs& in) const override {
    const BaseMotion& b = *in.style->base_motions().front().source;
    ParameterValue v;
    if (d.name == "hand") v.word = performed_hand(b) == Handedness::kLeft ? "left" : "right";
    if (d.name == "hold-duration")
      v.number = b.key_times[kLower].seconds - b.key_times[kLook].seconds;
    if (d.name == "look") v.flag = true;
    return v;
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override {
    const CharacterModel& m = *in.model;
    const BaseMotion& b = *in.style->base_motions().front().source;
    std::vector<KeyTime> times = shifted_key_times(b, in.start.time);
    const double authored = times[kLower].seconds - times[kLook].seconds;
    const double hold = bound(params, "hold-duration").value.number;
    for (size_t k = kLower; k < times.size(); ++k) times[k].seconds += hold - authored;
    snap_to_frames(times, in.start.time, in.fps);
    const Handedness hand = hand_of(bound(params, "hand").value.word);
    GestureMotion g = gesture_motion(*in.style, in.start, hand, times);
    if (hold < authored) {
      // A shortened hold would play the texture authored inside it (the impatient head shake)
      // faster, and a Hermite between the poses at look and lower bulges in a hold of a few
      // frames (impatient at 0.12 s: 2.78); the eyes, kept on the watch by the IK, drag the
      // forearm along (0.38 s: 2.11). Held still at look instead, fully from 7/8 of the authored
      // hold down, what the hold skipped eased out while the arm lowers.
      g.motion =
          frozen_hold(g.motion, g.key_times[kLook].seconds, g.key_times[kLower].seconds,
                      g.key_times[kEnd].seconds, std::min(1.0, 8.0 * (1.0 - hold / authored)));
    }

    MotionModelOutput out;
    out.motion = g.motion;
    out.key_times = g.key_times;
    out.invariants = footstep_invariants(m, *g.motion, g.key_times, g.phases, g.overrides);
    out.reports = g.notes;
    if (bound(params, "look").value.flag) {
      for (ActionInvariant& inv :
           style_invariants(m, in.style->style(), *g.motion, g.key_times, g.mirrored)) {
        out.invariants.push_back(std::move(inv));
      }
    }
    const Annotation* watch = b.find_annotation("watch");
    BodyPoint face{"", watch->bodypart, {watch->values[0], watch->values[1], watch->values[2]}};
    if (g.mirrored) face = mirror_point(m, face);
    const Handle& eyes = m.handle("Head.eyes");
    ActionGoal gaze;
    gaze.name = "gaze";
    gaze.kind = GoalKind::kDirection;
    gaze.handle = {"Head.eyes", eyes.bodypart, eyes.point};
    gaze.canonical = kLook;
    gaze.target_point = face;
    gaze.tolerance = 2.0 * kDegToRad;
    if (bound(params, "look").value.flag) out.goals.push_back(gaze);
    // The release (lower) is keyed by the gaze's deactivation, with the gaze still active.
    out.brackets = {{double(kLook), m.all_groups()}};
    return out;
  }
};

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "check-watch";
  e.summary = "raise the forearm, turn the wrist and look at the watch; hold; lower";
  e.requirements.motion_model = "check-watch";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  e.requirements.annotations = {{"watch", AnnotationShape::kPoint}};
  e.requirements.handedness = true;
  ParameterDecl hand =
      declare("hand", ParameterType::kEnumeration, "", "the arm that wears the watch");
  hand.choices = {"left", "right"};
  ParameterDecl hold = declare("hold-duration", ParameterType::kDuration, "s",
                               "seconds the eyes stay on the watch, from look to lower");
  hold.min = 0.0;
  hold.max = 10.0;
  ParameterDecl look = declare("look", ParameterType::kBoolean, "",
                               "the eyes follow the watch (the style's gaze invariants)");
  e.parameters = {hand, hold, look};
  e.goals = {{"gaze", GoalKind::kDirection, "Head.eyes +Z points at the watch face", "look",
              2.0 * kDegToRad}};
  e.achieve_goal = "look";
  e.release_goal = "lower";
  e.align_key_time = "start";
  e.factory = [] { return std::unique_ptr<MotionModel>(new CheckWatch()); };
  return e;
}

}  // namespace

MotionModelEntry check_watch_model() { return make_entry(); }

}  // namespace shaker::motion
