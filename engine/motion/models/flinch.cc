// flinch (a gesture for the sandbox's being hit, issue 14): a quick recoil — the head snapping
// back, the forearms thrown up before the face — held a moment, then eased back to rest. One base
// motion per style, authored for a hit from straight ahead; `from` (where the hit came from: a
// point, ACTOR:HANDLE or body:NAME) turns the head and trunk away from its side, as IK aims of
// the eyes at recoil and recover through a space-warp zeroed at start and end (fist-shake's way
// of aiming a gesture), so the recoil keeps its texture.
#include <cmath>

#include "ik/orientation_constraints.h"
#include "motion/footsteps.h"
#include "motion/gesture.h"
#include "motion/gesture_model.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/target_parameter.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

constexpr int kRecoil = 1, kRecover = 2;
constexpr double kAwayTolerance = 3.0 * kDegToRad;
// The face turns at most this far from a hit at the side (none from ahead or behind).
constexpr double kMaxTurn = 40.0 * kDegToRad;
constexpr double kGazeDistance = 1.5;  // m: the point the eyes are aimed along

struct Eyes {
  Vec3 at{0.0}, forward{0.0, 0.0, 1.0};
};

Eyes eyes_at(const CharacterModel& m, const Clip& motion, double t) {
  const Handle& eyes = m.handle("Head.eyes");
  Pose p;
  motion.pose(t, p);
  std::vector<Transform> w(size_t(m.bodypart_count()));
  world_transforms(m, p, w);
  return {w[size_t(eyes.bodypart)].apply(eyes.point),
          w[size_t(eyes.bodypart)].rotation * Vec3(0.0, 0.0, 1.0)};
}

// A hit from straight ahead of the actor (its default: the style's own recoil, unturned).
ParameterValue default_from(const ParameterDecl&, const ActionInputs&) {
  ParameterValue v;
  v.target.point = {0.0, 1.6, 2.0};
  return v;
}

// The eyes' direction at recoil turned about the vertical away from the hit's side.
Vec3 turned_away(const Eyes& e, const Vec3& source, double facing) {
  const double azimuth =
      std::remainder(std::atan2(source.x - e.at.x, source.z - e.at.z) - facing, 2.0 * kPi);
  return axis_angle({0.0, 1.0, 0.0}, -kMaxTurn * std::sin(azimuth)) * e.forward;
}

void turn_away(const ActionInputs& in, std::span<const BoundParameter> params, GestureMotion& g,
               MotionModelOutput& out) {
  const CharacterModel& m = *in.model;
  const Vec3 source = *target_world(bound(params, "from").value.target, in, in.start.time);
  const double recoil = g.key_times[kRecoil].seconds;
  const Eyes e = eyes_at(m, *g.motion, recoil);
  const Vec3 aim = e.at + kGazeDistance * turned_away(e, source, in.start.frame.facing);
  const Handle& eyes = m.handle("Head.eyes");
  const ik::ActorPoint origin{0, eyes.bodypart, eyes.point};
  // The feet on their plants at the keys (a predecessor may leave the root turned against them):
  // the clean-up then has nothing to move there that would turn the head off its aim.
  const std::vector<ActionInvariant> plants =
      footstep_invariants(m, *g.motion, g.key_times, g.phases, g.overrides);
  std::vector<GoalKey> keys;
  for (int k : {kRecoil, kRecover}) {
    GoalKey key{g.key_times[size_t(k)].seconds, plant_nails(plants, k)};
    key.constraints.push_back(
        std::make_shared<ik::AimConstraint>(origin, Vec3(0.0, 0.0, 1.0), aim, 0));
    keys.push_back(std::move(key));
  }
  const double zeros[] = {g.key_times.front().seconds, g.key_times.back().seconds};
  const GoalWarp warped = warp_to_goals(g.motion, keys, zeros, m.all_groups());
  g.motion = warped.clip;
  if (!warped.solved) out.reports.push_back("the IK did not turn the head away from the hit");
  ActionGoal goal;
  goal.name = "turned-away";
  goal.kind = GoalKind::kDirection;
  goal.handle = {"Head.eyes", eyes.bodypart, eyes.point};
  goal.canonical = kRecoil;
  goal.target = aim;
  goal.tolerance = kAwayTolerance;
  out.goals.push_back(goal);
}

GestureSpecial special() {
  ParameterDecl from = declare("from", ParameterType::kTarget, "m",
                               "where the hit came from (actor frame), ACTOR:HANDLE or body:NAME");
  from.min_point = {-50.0, -1.0, -50.0};
  from.max_point = {50.0, 50.0, 50.0};
  return {{from},
          {{"turned-away", GoalKind::kDirection,
            "Head.eyes turned away from the hit's side (up to 40 degrees), at recoil", "recoil",
            kAwayTolerance}},
          default_from,
          turn_away};
}

const GestureRow& row() {
  static const GestureRow r = {
      .name = "flinch",
      .summary = "recoil from a hit: head back and aside, forearms up; hold; recover",
      .key_times = {"start", "recoil", "recover", "end"},
      .achieve_goal = "recoil",
      .release_goal = "recover",
      .timing = {GestureTiming::kHold, "hold-duration",
                 "seconds held recoiled, from recoil to recover", "recoil", "recover", 5.0},
      .goals = {{"head-recoiled", "Head.eyes", "Waist", "recoil", 0.01, false,
                 "Head.eyes where the style's recoil pulls it back against the waist, at recoil"}},
      .special = special(),
  };
  return r;
}

std::unique_ptr<MotionModel> make() { return make_gesture_model(row(), flinch_model); }

}  // namespace

MotionModelEntry flinch_model() { return gesture_entry(row(), make); }

}  // namespace shaker::motion
