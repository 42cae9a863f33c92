#include "motion/stance.h"

#include <algorithm>
#include <cmath>

#include "clip/space_warp.h"
#include "core/error.h"
#include "ik/position_constraints.h"
#include "ik/solver.h"
#include "motion/actor_frame.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

bool planted(FootState s) { return s != FootState::kFree; }

double heading_difference(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

bool same_place(const FootPlacement& a, const FootPlacement& b, const StanceOptions& o) {
  return glm::length(a.ball - b.ball) <= o.tolerance &&
         glm::length(a.heel - b.heel) <= o.tolerance &&
         heading_difference(a.heading, b.heading) <= o.heading_tolerance;
}

// The phases of one foot, in time order.
std::vector<size_t> phases_of(std::span<const FootPhase> phases, int foot) {
  std::vector<size_t> out;
  for (size_t i = 0; i < phases.size(); ++i) {
    if (phases[i].foot == foot) out.push_back(i);
  }
  std::sort(out.begin(), out.end(),
            [&](size_t a, size_t b) { return phases[a].from < phases[b].from; });
  return out;
}

// The motion's pose at t with one leg moved (IK on its group alone) to put the foot's ball and
// heel at the given points.
Pose leg_pose(const Clip& motion, int foot, double t, const Vec3& ball, const Vec3& heel) {
  const CharacterModel& m = motion.model();
  Pose p;
  motion.pose(t, p);
  std::vector<ik::ConstraintPtr> c;
  for (const auto& [handle, at] :
       {std::pair{ball_handle(m, foot), ball}, std::pair{heel_handle(m, foot), heel}}) {
    c.push_back(std::make_shared<ik::NailConstraint>(ik::actor_point(m, handle), at, 0));
  }
  const Pose reference = p;
  ik::IkActor a{&m, p, &reference, ik::live_dofs(m, group_bit(m.bodypart(foot).group))};
  ik::Solver().solve(std::span(&a, 1), c, t);
  return a.pose;
}

FootPlacement placement(const CharacterModel& m, const Pose& pose, int foot) {
  std::vector<Transform> w(size_t(m.bodypart_count()));
  world_transforms(m, pose, w);
  const Handle& ball = m.handle(ball_handle(m, foot));
  const Handle& heel = m.handle(heel_handle(m, foot));
  return {foot, w[ball.bodypart].apply(ball.point), w[heel.bodypart].apply(heel.point),
          heading(w[toes_of(m, foot)].rotation)};
}

}  // namespace

std::vector<FootPlacement> measure_stance(const CharacterModel& m, const Pose& pose) {
  std::vector<FootPlacement> out;
  for (int b = 0; b < m.bodypart_count(); ++b) {
    if (m.find_handle(ball_handle(m, b)) < 0 || m.find_handle(heel_handle(m, b)) < 0) continue;
    out.push_back(placement(m, pose, b));
  }
  return out;
}

StanceFit fit_stance(const ClipPtr& motion, std::span<const KeyTime> key_times,
                     std::span<const FootPhase> phases, const Pose& start, const StanceOptions& o) {
  const CharacterModel& m = motion->model();
  StanceFit fit{motion, {phases.begin(), phases.end()}, {}, {}};
  const double t0 = key_times.front().seconds;
  Pose authored;
  motion->pose(t0, authored);
  const std::vector<FootPlacement> real = measure_stance(m, start);
  double step_start = t0;
  SpaceWarpKeys warp;
  GroupSet stepped = kNoGroups;
  for (const FootPlacement& r : real) {
    const std::vector<size_t> mine = phases_of(fit.phases, r.foot);
    if (mine.empty()) continue;
    const FootPlacement a = placement(m, authored, r.foot);
    const std::string foot = m.bodypart(r.foot).name;
    const PlantOverride at_real{r.foot, r.ball, r.heel, r.heading};
    FootPhase& first = fit.phases[mine.front()];
    if (same_place(r, a, o)) {
      if (planted(first.state)) fit.overrides.push_back(at_real);
      continue;
    }
    const bool lifts_later = std::any_of(mine.begin() + 1, mine.end(), [&](size_t i) {
      return fit.phases[i].state == FootState::kFree;
    });
    if (planted(first.state) && lifts_later) {
      fit.overrides.push_back(at_real);
      fit.notes.push_back(foot + ": first plant extended to where the foot stands");
      continue;
    }
    if (!planted(first.state)) {
      // Delete the opening step when it lands where the foot already is.
      auto landing = std::find_if(mine.begin(), mine.end(),
                                  [&](size_t i) { return planted(fit.phases[i].state); });
      if (landing == mine.end()) continue;
      Pose at_landing;
      motion->pose(canonical_to_seconds(key_times, fit.phases[*landing].from), at_landing);
      if (!same_place(r, placement(m, at_landing, r.foot), o)) continue;
      for (auto i = mine.begin(); i != landing; ++i)
        fit.phases[*i].state = fit.phases[*landing].state;
      fit.overrides.push_back(at_real);
      fit.notes.push_back(foot + ": opening step deleted (the foot is already where it lands)");
      continue;
    }
    // Planted throughout: insert a step from the real placement to the authored one.
    const double lift = step_start, strike = step_start + o.step_seconds;
    if (strike > key_times[1].seconds + 1e-9) {
      throw Error("stance: an inserted step of " + foot + " needs " + format_number(strike - t0) +
                  " s but the motion's first phase lasts " +
                  format_number(key_times[1].seconds - t0) + " s");
    }
    const double c_lift = seconds_to_canonical(key_times, lift);
    const double c_strike = seconds_to_canonical(key_times, strike);
    const FootPhase rest_of_first{r.foot, first.state, c_strike, first.to};
    first.to = c_strike;
    first.state = FootState::kFree;
    if (c_lift > first.from) {
      fit.phases.push_back({r.foot, rest_of_first.state, first.from, c_lift});
      first.from = c_lift;
    }
    fit.phases.push_back(rest_of_first);
    fit.overrides.push_back(at_real);
    const GroupSet leg = group_bit(m.bodypart(r.foot).group);
    if (lift > t0) warp.pose(m, lift, leg_pose(*motion, r.foot, lift, r.ball, r.heel), leg);
    const Vec3 up(0.0, o.lift, 0.0);
    const double mid = 0.5 * (lift + strike);
    warp.pose(
        m, mid,
        leg_pose(*motion, r.foot, mid, 0.5 * (r.ball + a.ball) + up, 0.5 * (r.heel + a.heel) + up),
        leg);
    warp.zero(m, strike, leg);
    stepped |= leg;
    fit.notes.push_back(foot + ": step inserted from where the foot stands");
    step_start = strike;
  }
  if (stepped != kNoGroups) {
    // The motion starts from the actor's real pose on the root and every leg, and is back on
    // its own by the last strike (the legs that do not step, and the root, are zeroed there).
    GroupSet legs = kNoGroups;
    for (const FootPlacement& r : real) legs |= group_bit(m.bodypart(r.foot).group);
    warp.pose(m, t0, start, legs | group_bit(root_group(m)));
    warp.zero(m, step_start, (legs & ~stepped) | group_bit(root_group(m)));
    SpaceWarpOptions options;
    fit.motion = make_space_warp(motion, warp, options);
  }
  std::sort(fit.phases.begin(), fit.phases.end(), [](const FootPhase& a, const FootPhase& b) {
    return a.foot < b.foot || (a.foot == b.foot && a.from < b.from);
  });
  return fit;
}

}  // namespace shaker::motion
