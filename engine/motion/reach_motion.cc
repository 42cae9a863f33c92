#include "motion/reach_motion.h"

#include "clip/mirror.h"
#include "ik/position_constraints.h"
#include "motion/base_motion_blend.h"
#include "motion/base_motion_weights.h"
#include "motion/gesture.h"
#include "motion/goal_warp.h"
#include "motion/stance.h"
#include "motion/style_invariants.h"

namespace shaker::motion {

namespace {

constexpr int kTouch = 1, kRelease = 2;
constexpr std::string_view kFeet[] = {"L_Foot.heel", "L_Foot.ball", "R_Foot.heel", "R_Foot.ball"};

Vec3 annotated_target(const BaseMotion& b) {
  const Annotation* a = b.find_annotation("target");
  return {a->values[0], a->values[1], a->values[2]};
}

std::vector<WeightedClip> weighted(std::span<const ReachCandidate> cs, const Vec3& local) {
  std::vector<Vec3> points;
  for (const ReachCandidate& c : cs) points.push_back(c.point);
  std::vector<WeightedClip> inputs;
  for (const MotionWeight& w : scattered_weights(points, local)) {
    inputs.push_back({cs[w.index].clip, cs[w.index].source->key_times, w.weight});
  }
  return inputs;
}

const ReachCandidate& dominant(std::span<const ReachCandidate> cs, const Vec3& local) {
  std::vector<Vec3> points;
  for (const ReachCandidate& c : cs) points.push_back(c.point);
  return cs[scattered_weights(points, local).front().index];
}

ActionInvariant palm_contact(const std::string& palm, const ik::ActorPoint& p, const Vec3& at) {
  ActionInvariant contact;
  contact.name = palm + " on target";
  contact.kind = InvariantKind::kNail;
  contact.handle = {palm, p.bodypart, p.local};
  contact.point = at;
  contact.from = kTouch;
  contact.to = kRelease;
  contact.priority = 1;
  return contact;
}

}  // namespace

std::vector<ReachCandidate> reach_candidates(const PreparedStyle& style, Handedness hand) {
  std::vector<ReachCandidate> out;
  for (const PreparedBaseMotion& pb : style.base_motions()) {
    ReachCandidate c{annotated_target(*pb.source), pb.clip, pb.source, false};
    if (performed_hand(*pb.source) != hand) {
      c.point.x = -c.point.x;
      c.clip = make_mirror(pb.clip);
      c.mirrored = true;
    }
    out.push_back(std::move(c));
  }
  return out;
}

bool ReachBox::contains(const Vec3& p) const {
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}

ReachBox reach_box(std::span<const ReachCandidate> cs) {
  ReachBox b{Vec3(1e9), Vec3(-1e9)};
  for (const ReachCandidate& c : cs) {
    b.lo = glm::min(b.lo, c.point);
    b.hi = glm::max(b.hi, c.point);
  }
  b.lo -= kReachMargin;
  b.hi += kReachMargin;
  return b;
}

double reach_touch_seconds(std::span<const ReachCandidate> cs, const Vec3& local) {
  const std::vector<KeyTime> times = blend_key_times(weighted(cs, local), 0.0);
  return times[kTouch].seconds - times.front().seconds;
}

ActionInputs standing_inputs(const ActionInputs& in) {
  ActionInputs out = in;
  const double floor_y = in.start.frame.origin.y;
  if (stands_on_floor(*in.model, in.start.pose, floor_y)) {
    out.start.frame =
        frame_over_feet(*in.model, in.start.pose, stance_facing(*in.model, in.start.pose), floor_y);
  }
  return out;
}

MotionModelOutput reach_motion(const ActionInputs& in, std::span<const ReachCandidate> cs,
                               const ReachRequest& r) {
  const CharacterModel& m = *in.model;
  MotionModelOutput out;
  const Vec3 local = in.start.frame.to_local(r.target);
  const std::vector<WeightedClip> inputs = weighted(cs, local);
  const ReachCandidate& lead = dominant(cs, local);
  std::vector<KeyTime> times = blend_key_times(inputs, in.start.time);
  const double early = r.touch_time ? *r.touch_time - times[kTouch].seconds : 0.0;
  const double stretch = r.hold - (times[kRelease].seconds - times[kTouch].seconds);
  times[kTouch].seconds += early;
  for (size_t k = kRelease; k < times.size(); ++k) times[k].seconds += early + stretch;
  snap_to_frames(times, in.start.time, in.fps);
  const BlendedMotion blended = blend_base_motions(inputs, times);
  std::vector<FootPhase> phases = foot_phases(*lead.source);
  if (lead.mirrored) phases = mirror_phases(m, phases);
  StanceFit stance =
      fit_stance(place_in_frame(blended.clip, in.start.frame), times, phases, in.start.pose);
  const ClipPtr placed = stance.motion;
  out.reports.insert(out.reports.end(), stance.notes.begin(), stance.notes.end());

  const std::string palm = r.hand == Handedness::kLeft ? "L_Hand.palm" : "R_Hand.palm";
  const ik::ActorPoint palm_point = ik::actor_point(m, palm);
  std::vector<GoalKey> keys;
  for (int k : {kTouch, kRelease}) {
    if (k == kRelease && times[kRelease].seconds == times[kTouch].seconds) break;
    Pose p;
    placed->pose(times[k].seconds, p);
    GoalKey key{times[k].seconds, hold_handles(m, p, kFeet)};
    key.constraints.push_back(std::make_shared<ik::NailConstraint>(palm_point, r.target, 1));
    keys.push_back(std::move(key));
  }
  const double zeros[] = {times.front().seconds, times.back().seconds};
  const GoalWarp warped = warp_to_goals(placed, keys, zeros, m.all_groups());

  out.motion = warped.clip;
  out.key_times = times;
  out.invariants = footstep_invariants(m, *out.motion, times, stance.phases, stance.overrides);
  const ActionInvariant contact = palm_contact(palm, palm_point, r.target);
  out.invariants.push_back(contact);
  if (r.look) {
    const bool mirrored = performed_hand(*in.style->base_motions().front().source) != r.hand;
    for (ActionInvariant& inv :
         style_invariants(m, in.style->style(), *out.motion, times, mirrored)) {
      out.invariants.push_back(std::move(inv));
    }
  }
  ActionGoal goal;
  goal.name = r.goal_name;
  goal.handle = contact.handle;
  goal.canonical = kTouch;
  goal.target = r.target;
  goal.tolerance = kReachPalmTolerance;
  out.goals.push_back(goal);
  // The touch is bracketed; the release needs no bracket of its own: the contact's
  // deactivation keys it, with the invariants still active there (a bracket on the frame after
  // would key the pose without them).
  out.brackets = {{double(kTouch), m.all_groups()}};
  if (!warped.solved) out.reports.push_back("the IK did not meet every goal at its key");
  return out;
}

}  // namespace shaker::motion
