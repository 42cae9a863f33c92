#include "motion/goal_warp.h"

#include <algorithm>

#include "clip/space_warp.h"
#include "core/error.h"
#include "ik/position_constraints.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

void check_times(const Clip& motion, std::span<const GoalKey> keys,
                 std::span<const double> zero_times) {
  std::vector<double> all;
  for (const GoalKey& k : keys) all.push_back(k.time);
  all.insert(all.end(), zero_times.begin(), zero_times.end());
  const TimeInterval span = motion.interval();
  for (double t : all) {
    if (!std::isfinite(t) || !span.contains(t)) {
      throw Error("goal warp: key time " + format_number(t) + " is outside the motion (" +
                  format_number(span.start) + ".." + format_number(span.end) + " s)");
    }
  }
  std::sort(all.begin(), all.end());
  if (std::adjacent_find(all.begin(), all.end()) != all.end()) {
    throw Error("goal warp: two keys at one time");
  }
}

}  // namespace

std::vector<ik::ConstraintPtr> hold_handles(const CharacterModel& model, const Pose& pose,
                                            std::span<const std::string_view> handles) {
  std::vector<ik::ConstraintPtr> out;
  for (std::string_view h : handles) {
    const ik::ActorPoint p = ik::actor_point(model, h);
    out.push_back(
        std::make_shared<ik::NailConstraint>(p, world_point(model, pose, p.bodypart, p.local), 0));
  }
  return out;
}

GoalWarp warp_to_goals(const ClipPtr& motion, std::span<const GoalKey> keys,
                       std::span<const double> zero_times, GroupSet groups, double fps,
                       const ik::SolverOptions& solver_options) {
  if (!motion) throw Error("goal warp: null motion");
  check_times(*motion, keys, zero_times);
  const CharacterModel& model = motion->model();
  ik::Solver solver(solver_options);
  SpaceWarpKeys warp;
  GoalWarp out;
  for (const GoalKey& k : keys) {
    Pose blended;
    motion->pose(k.time, blended);
    ik::IkActor actor{&model, blended, &blended, ik::live_dofs(model, groups)};
    const ik::IkResult r = solver.solve(std::span(&actor, 1), k.constraints, k.time);
    out.solved = out.solved && r.solved;
    out.residuals.push_back(
        r.residuals.empty() ? 0.0 : *std::max_element(r.residuals.begin(), r.residuals.end()));
    // Clamped tangents: the goal is reached without the displacement carrying the body past it
    // (a palm that must stay on its target would otherwise slide on into the hold).
    warp.pose(model, k.time, actor.pose, groups, WarpTangents::kClamped);
  }
  for (double t : zero_times) warp.zero(model, t, groups, WarpTangents::kClamped);
  SpaceWarpOptions options;
  options.fps = fps;
  out.clip = warp.empty() ? motion : make_space_warp(motion, warp, options);
  return out;
}

std::vector<ik::ConstraintPtr> plant_nails(std::span<const ActionInvariant> invariants,
                                           double canonical) {
  std::vector<ik::ConstraintPtr> out;
  for (const ActionInvariant& inv : invariants) {
    if (!inv.plant || inv.kind != InvariantKind::kNail) continue;
    if (inv.from > canonical || inv.to < canonical) continue;
    const ik::ActorPoint p{0, inv.handle.bodypart, inv.handle.point};
    out.push_back(std::make_shared<ik::NailConstraint>(p, inv.point, 0));
  }
  return out;
}

}  // namespace shaker::motion
