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

struct InsertedStep {
  FootPlacement from, to;  // the real placement, the authored one
  double lift = 0.0, strike = 0.0;
};

// The motion with the steps inserted: it starts from the actor's real pose on the root and every
// leg and is back on its own by the last strike (the legs that do not step, `still`, and the
// root are zeroed there). The root's warp comes first so that each stepping leg is solved on
// the root it will have: a waiting foot is keyed where it stands every kWaitKey seconds until
// it lifts (it does not drift under its plant, which would kink the clean-up's displacement
// where the plant ends), and every step key has clamped tangents, so the foot leaves the floor
// and lands from rest.
ClipPtr with_inserted_steps(const ClipPtr& motion, const Pose& start,
                            std::span<const InsertedStep> steps, GroupSet still, double t0,
                            const StanceOptions& o) {
  constexpr double kWaitKey = 0.1;
  constexpr WarpTangents kRest = WarpTangents::kClamped;
  const CharacterModel& m = motion->model();
  const double last_strike = steps.back().strike;
  const GroupSet root = group_bit(root_group(m));
  SpaceWarpKeys root_keys;
  root_keys.pose(m, t0, start, root).zero(m, last_strike, root);
  const ClipPtr rooted = make_space_warp(motion, root_keys);
  SpaceWarpKeys warp = root_keys;
  warp.pose(m, t0, start, still).zero(m, last_strike, still);
  for (const InsertedStep& s : steps) {
    const int foot = s.from.foot;
    const GroupSet leg = group_bit(m.bodypart(foot).group);
    warp.pose(m, t0, start, leg, kRest);
    for (double t = t0 + kWaitKey; t < s.lift - 1e-9; t += kWaitKey)
      warp.pose(m, t, leg_pose(*rooted, foot, t, s.from.ball, s.from.heel), leg, kRest);
    if (s.lift > t0)
      warp.pose(m, s.lift, leg_pose(*rooted, foot, s.lift, s.from.ball, s.from.heel), leg, kRest);
    const Vec3 up(0.0, o.lift, 0.0);
    const double mid = 0.5 * (s.lift + s.strike);
    if (o.step_keys <= 1) {
      warp.pose(m, mid,
                leg_pose(*rooted, foot, mid, 0.5 * (s.from.ball + s.to.ball) + up,
                         0.5 * (s.from.heel + s.to.heel) + up),
                leg, kRest);
    }
    // More keys along the way (eased out and in, on a parabola o.lift high): between keys the
    // warp interpolates the leg's joints, and from the middle one alone a foot stepping far hung
    // back and then rushed onto its place in the step's last frames.
    for (int k = 1; o.step_keys > 1 && k <= o.step_keys; ++k) {
      const double u = double(k) / (o.step_keys + 1), e = u * u * (3.0 - 2.0 * u);
      const double t = s.lift + u * (s.strike - s.lift);
      const Vec3 arc(0.0, 4.0 * o.lift * u * (1.0 - u), 0.0);
      warp.pose(m, t,
                leg_pose(*rooted, foot, t, s.from.ball + e * (s.to.ball - s.from.ball) + arc,
                         s.from.heel + e * (s.to.heel - s.from.heel) + arc),
                leg, kRest);
    }
    warp.zero(m, s.strike, leg, kRest);
  }
  return make_space_warp(motion, warp);
}

// How long each inserted step takes: the options' step, shortened (to no less than
// kShortestStep) so that the feet that need one — planted throughout in the motion, standing
// elsewhere in fact — all step, one after the other, within the motion's first phase; 0 when
// even the shortest steps do not fit (the feet then stay where they stand).
constexpr double kShortestStep = 0.25;
double inserted_step_seconds(const CharacterModel& m, std::span<const FootPlacement> real,
                             const Pose& authored, std::span<const FootPhase> phases,
                             std::span<const KeyTime> key_times, const StanceOptions& o) {
  int steps = 0;
  for (const FootPlacement& r : real) {
    const std::vector<size_t> mine = phases_of(phases, r.foot);
    if (mine.empty() || !planted(phases[mine.front()].state)) continue;
    const bool lifts = std::any_of(mine.begin() + 1, mine.end(),
                                   [&](size_t i) { return phases[i].state == FootState::kFree; });
    if (!lifts && !same_place(r, placement(m, authored, r.foot), o)) ++steps;
  }
  if (steps == 0) return o.step_seconds;
  const double room = (key_times[1].seconds - key_times.front().seconds) / steps;
  return room < kShortestStep - 1e-9 ? 0.0 : std::min(o.step_seconds, room);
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

namespace {

Vec3 stance_centre(std::span<const FootPlacement> feet) {
  Vec3 sum(0.0);
  for (const FootPlacement& f : feet) sum += f.ball + f.heel;
  return feet.empty() ? sum : sum / double(2 * feet.size());
}

}  // namespace

ActorFrame frame_over_feet(const CharacterModel& m, const Pose& pose, double facing,
                           double floor_y) {
  ActorFrame f;
  f.facing = facing;
  const Vec3 real = stance_centre(measure_stance(m, pose));
  const Vec3 rest = f.rotation() * stance_centre(measure_stance(m, m.rest_pose()));
  f.origin = {real.x - rest.x, floor_y, real.z - rest.z};
  return f;
}

double stance_facing(const CharacterModel& m, const Pose& pose) {
  const std::vector<FootPlacement> real = measure_stance(m, pose);
  const std::vector<FootPlacement> rest = measure_stance(m, m.rest_pose());
  // Summed as unit vectors: headings either side of +-pi average to the one between them.
  double s = 0.0, c = 0.0;
  for (size_t i = 0; i < real.size(); ++i) {
    s += std::sin(real[i].heading - rest[i].heading);
    c += std::cos(real[i].heading - rest[i].heading);
  }
  return real.empty() ? 0.0 : std::atan2(s, c);
}

bool stands_on_floor(const CharacterModel& m, const Pose& pose, double floor_y, double tolerance) {
  const std::vector<FootPlacement> real = measure_stance(m, pose);
  const std::vector<FootPlacement> rest = measure_stance(m, m.rest_pose());
  for (size_t i = 0; i < real.size(); ++i) {
    if (std::abs(real[i].ball.y - floor_y - rest[i].ball.y) > tolerance ||
        std::abs(real[i].heel.y - floor_y - rest[i].heel.y) > tolerance)
      return false;
  }
  return true;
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
  std::vector<InsertedStep> steps;
  GroupSet stepped = kNoGroups;
  const double step_seconds = inserted_step_seconds(m, real, authored, fit.phases, key_times, o);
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
    if (step_seconds == 0.0) {
      // No room for a step before the motion's second key-time: the foot stays planted where it
      // stands (the clean-up's legs reach the difference).
      fit.overrides.push_back(at_real);
      fit.notes.push_back(foot +
                          ": no room for a step in the motion's first phase; planted where "
                          "it stands");
      continue;
    }
    // Planted throughout: insert a step from the real placement to the authored one.
    const double lift = step_start, strike = step_start + step_seconds;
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
    steps.push_back({r, a, lift, strike});
    stepped |= group_bit(m.bodypart(r.foot).group);
    fit.notes.push_back(foot + ": step inserted from where the foot stands");
    step_start = strike;
  }
  if (stepped != kNoGroups) {
    GroupSet legs = kNoGroups;
    for (const FootPlacement& r : real) legs |= group_bit(m.bodypart(r.foot).group);
    fit.motion = with_inserted_steps(motion, start, steps, legs & ~stepped, t0, o);
  }
  std::sort(fit.phases.begin(), fit.phases.end(), [](const FootPhase& a, const FootPhase& b) {
    return a.foot < b.foot || (a.foot == b.foot && a.from < b.from);
  });
  return fit;
}

}  // namespace shaker::motion
