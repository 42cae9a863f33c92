// fist-shake (thesis appendix B, 8.1.2, a gesture): the actor raises a fist and shakes it in
// anger at a selectable target. One base motion per style; `hand` mirrors it; repetitions counts
// the shakes (the cycle between raise and shaken, authored to end in the pose it starts from).
// The target is met as the thesis meets it (5.3, its fist-shake example): an aim of the fist from
// the shoulder applied at the start and the end of the shaking only, as IK poses through a
// space-warp, so the shakes keep their texture under a constant displacement.
#include "ik/orientation_constraints.h"
#include "motion/gesture.h"
#include "motion/gesture_model.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/target_parameter.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

constexpr int kRaise = 1, kShaken = 2;
constexpr double kAimTolerance = 3.0 * kDegToRad;

// The shaking arm's shoulder (its Bicep's joint) and fist (the palm) at `t`.
struct Arm {
  int bicep = 0, hand = 0;
  Transform bicep_frame, hand_frame;
  Vec3 shoulder{0.0}, fist{0.0};
};

Arm arm_at(const CharacterModel& m, const Clip& motion, double t, bool left) {
  Arm a;
  a.bicep = m.bodypart_index(left ? "L_Bicep" : "R_Bicep");
  const Handle& palm = m.handle(left ? "L_Hand.palm" : "R_Hand.palm");
  a.hand = palm.bodypart;
  Pose p;
  motion.pose(t, p);
  std::vector<Transform> w(size_t(m.bodypart_count()));
  world_transforms(m, p, w);
  a.bicep_frame = w[size_t(a.bicep)];
  a.hand_frame = w[size_t(a.hand)];
  a.shoulder = a.bicep_frame.translation;
  a.fist = a.hand_frame.apply(palm.point);
  return a;
}

// Where the style shakes its fist: 3 m from the shoulder along the fist's direction at raise.
ParameterValue default_target(const ParameterDecl&, const ActionInputs& in) {
  const BaseMotion& b = *in.style->base_motions().front().source;
  const Arm a = arm_at(*in.model, *in.style->base_motions().front().clip,
                       b.key_times[kRaise].seconds, performed_hand(b) == Handedness::kLeft);
  ParameterValue v;
  v.target.point = a.shoulder + 3.0 * glm::normalize(a.fist - a.shoulder);
  return v;
}

void aim_at_target(const ActionInputs& in, std::span<const BoundParameter> params, GestureMotion& g,
                   MotionModelOutput& out) {
  const CharacterModel& m = *in.model;
  const bool left = bound(params, "hand").value.word == "left";
  const Vec3 target = *target_world(bound(params, "target").value.target, in, in.start.time);
  const double raise = g.key_times[kRaise].seconds, shaken = g.key_times[kShaken].seconds;
  // The fist's direction from the shoulder, fixed in the upper arm, aimed at the target by the
  // arm and torso at raise and shaken (the feet, legs and root keep the gesture's motion).
  const Arm at_raise = arm_at(m, *g.motion, raise, left);
  const Vec3 line = glm::normalize(at_raise.fist - at_raise.shoulder);
  const Vec3 axis = glm::conjugate(at_raise.bicep_frame.rotation) * line;
  // Turned towards the target about the vertical only: the style's fist keeps its elevation (a
  // raised fist shaken at someone ahead stays raised), its line passing over or under the target.
  const Vec3 across{target.x - at_raise.shoulder.x, 0.0, target.z - at_raise.shoulder.z};
  const double horizontal = std::hypot(line.x, line.z);
  const Vec3 aim_dir = glm::length(across) > 1e-6 && horizontal > 1e-6
                           ? glm::normalize(across) * horizontal + Vec3(0.0, line.y, 0.0)
                           : line;
  const Vec3 aim = at_raise.shoulder + glm::length(across) / std::max(horizontal, 1e-6) * aim_dir;
  std::vector<GoalKey> keys;
  for (double t : {raise, shaken}) {
    GoalKey key{t, {}};
    key.constraints.push_back(std::make_shared<ik::AimConstraint>(
        ik::ActorPoint{0, at_raise.bicep, Vec3(0.0)}, axis, aim, 0));
    keys.push_back(std::move(key));
  }
  GroupSet groups =
      group_bit(m.group_index("Torso")) | group_bit(m.group_index(left ? "Left_Arm" : "Right_Arm"));
  const double zeros[] = {g.key_times.front().seconds, g.key_times.back().seconds};
  const GoalWarp warped = warp_to_goals(g.motion, keys, zeros, groups);
  g.motion = warped.clip;
  if (!warped.solved) out.reports.push_back("the IK did not aim the fist at its target");
  // The goal as the metrics read it: from the fist along the same line (collinear with the
  // shoulder, so it meets the target where the aim does), in the hand's frame at raise.
  const Arm aimed = arm_at(m, *g.motion, raise, left);
  ActionGoal goal;
  goal.name = "aim";
  goal.kind = GoalKind::kDirection;
  const std::string palm = left ? "L_Hand.palm" : "R_Hand.palm";
  goal.handle = {palm, aimed.hand, m.handle(palm).point};
  goal.axis =
      glm::conjugate(aimed.hand_frame.rotation) * glm::normalize(aimed.fist - aimed.shoulder);
  goal.canonical = kRaise;
  goal.target = aim;
  goal.tolerance = kAimTolerance;
  out.goals.push_back(goal);
}

GestureSpecial special() {
  ParameterDecl target =
      declare("target", ParameterType::kTarget, "m",
              "what the fist is shaken at (actor frame), ACTOR:HANDLE or body:NAME");
  target.min_point = {-20.0, -1.0, 0.5};
  target.max_point = {20.0, 20.0, 50.0};
  return {
      {target},
      {{"aim", GoalKind::kDirection,
        "the fist's line from the shoulder turned towards the target (the style's elevation kept)",
        "raise", kAimTolerance}},
      default_target,
      aim_at_target};
}

const GestureRow& row() {
  static const GestureRow r = {
      .name = "fist-shake",
      .summary = "raise a fist and shake it in anger at a target; lower it",
      .key_times = {"start", "raise", "shaken", "end"},
      .achieve_goal = "raise",
      .release_goal = "shaken",
      .side = GestureSide::kHand,
      .side_summary = "the hand that shakes its fist (the other mirrors the base motion)",
      .timing = {GestureTiming::kRepeat, "repetitions",
                 "shakes of the fist (the cycle from raise to shaken)", "raise", "shaken", 12.0},
      .goals = {{"fist", "R_Hand.palm", "Chest", "raise", 0.01, false,
                 "the raised fist (R_Hand.palm) where the style holds it before the chest, at "
                 "raise"}},
      .special = special(),
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), fist_shake_model); }

}  // namespace

MotionModelEntry fist_shake_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
