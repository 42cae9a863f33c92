#include "motion/jump_flight.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "clip/sampled_primitive.h"
#include "clip/trajectory.h"
#include "core/error.h"
#include "ik/solver.h"
#include "motion/footsteps.h"
#include "motion/goal_warp.h"
#include "motion/stance.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

double flight_seconds(double y0, double y1, double apex, double gravity) {
  const double up = std::max(0.0, apex - y0), down = std::max(0.0, apex - y1);
  return std::sqrt(2.0 * up / gravity) + std::sqrt(2.0 * down / gravity);
}

double apex_of_flight(double y0, double y1, double seconds, double gravity) {
  // y(s) = y0 + v s - g s^2 / 2 with y(T) = y1; its highest point over [0, T].
  const double v = (y1 - y0) / seconds + 0.5 * gravity * seconds;
  return v > 0.0 ? y0 + v * v / (2.0 * gravity) : y0;
}

namespace {

// The pose carried rigidly a fraction u of the way from where the base motion lands onto where
// the jump lands (u = 0 up to take-off, 1 from landing on, eased in between so that the turn
// starts and ends at rest), then placed in the world at the take-off frame.
Pose carried(const Pose& p, const FlightPlan& plan, double u) {
  const double s = u * u * (3.0 - 2.0 * u);
  const Vec3 o = plan.base_landing.origin;
  const Quat turn = axis_angle({0.0, 1.0, 0.0}, s * (plan.to.facing - plan.base_landing.facing));
  Pose out = p;
  out.root = plan.from.to_world(o + s * (plan.to.origin - o) + turn * (p.root - o));
  out.rotations[0] = plan.from.rotation() * turn * p.rotations[0];
  return out;
}

int frame_at(double t, double start, double fps) { return int(std::lround((t - start) * fps)); }

// The Hermite displacement that is zero at both ends of [a, b] with slope `slope` at `a`
// (at_start) or at `b`: h10 = s^3 - 2s^2 + s, h11 = s^3 - s^2, times the interval's length.
Vec3 velocity_match(double t, double a, double b, const Vec3& slope, bool at_start) {
  const double T = b - a, s = std::clamp((t - a) / T, 0.0, 1.0);
  const double h = at_start ? s * s * s - 2.0 * s * s + s : s * s * s - s * s;
  return h * T * slope;
}

// `p` with its root moved by `by` and its legs solved so that the feet stay where they are
// (the push and the absorption happen on planted feet).
void displace_on_planted_feet(const CharacterModel& m, Pose& p, const Vec3& by, double t) {
  std::vector<std::string> names;
  GroupSet legs = kNoGroups;
  for (const FootPlacement& f : measure_stance(m, p)) {
    names.push_back(heel_handle(m, f.foot));
    names.push_back(ball_handle(m, f.foot));
    for (int b = f.foot; b >= 0 && m.bodypart(b).parent >= 0; b = m.bodypart(b).parent)
      legs |= group_bit(m.bodypart(b).group);
  }
  const std::vector<std::string_view> held(names.begin(), names.end());
  const std::vector<ik::ConstraintPtr> feet = hold_handles(m, p, held);
  p.root += by;
  const Pose reference = p;
  ik::IkActor a{&m, p, &reference, ik::live_dofs(m, legs)};
  ik::Solver().solve(std::span(&a, 1), feet, t);
  p = a.pose;
}

void check_plan(const Clip& base, const FlightPlan& p) {
  const TimeInterval iv = base.interval();
  const bool ordered = iv.start <= p.crouch && p.crouch < p.takeoff && p.takeoff < p.landing &&
                       p.landing < p.absorb && p.absorb <= iv.end;
  if (!ordered || !(p.fps > 0.0)) {
    throw Error(
        "jump: expected start <= crouch < takeoff < land < absorb <= end within the base "
        "motion and a positive frame rate");
  }
}

}  // namespace

ClipPtr ballistic_jump(const ClipPtr& base, const FlightPlan& plan, double gravity) {
  check_plan(*base, plan);
  const CharacterModel& m = base->model();
  const TimeInterval iv = base->interval();
  const int n = frame_at(iv.end, iv.start, plan.fps) + 1;
  std::vector<Pose> poses(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = std::min(iv.end, iv.start + i / plan.fps);
    Pose p;
    base->pose(t, p);
    const double u = std::clamp((t - plan.takeoff) / (plan.landing - plan.takeoff), 0.0, 1.0);
    poses[size_t(i)] = carried(p, plan, u);
  }
  const auto com = [&](int i) { return centre_of_mass(m, poses[size_t(i)]); };
  const int ic = frame_at(plan.crouch, iv.start, plan.fps);
  const int i0 = frame_at(plan.takeoff, iv.start, plan.fps);
  const int i1 = frame_at(plan.landing, iv.start, plan.fps);
  const int ia = frame_at(plan.absorb, iv.start, plan.fps);
  // The arc from the centre of mass at take-off to where it is at landing, and its frame steps
  // just after take-off and just before landing (what a frame-to-frame measure sees).
  const double T = plan.landing - plan.takeoff, h = 1.0 / plan.fps;
  const Vec3 c0 = com(i0), c1 = com(i1);
  const Vec3 v0 = (c1 - c0) / T + Vec3(0.0, 0.5 * gravity * T, 0.0);
  const Vec3 leave = v0 - Vec3(0.0, 0.5 * gravity * h, 0.0);
  const Vec3 meet = v0 - Vec3(0.0, gravity * T - 0.5 * gravity * h, 0.0);
  const Vec3 push_slope = leave - (c0 - com(i0 - 1)) / h;
  const Vec3 land_slope = meet - (com(i1 + 1) - c1) / h;
  // The vertical push is the crouch's; the horizontal one (a jump back or sideways from a base
  // motion that pushes forward) twice as long, so the root shifts before it surges.
  const Vec3 up(0.0, push_slope.y, 0.0), across(push_slope.x, 0.0, push_slope.z);
  const double run_up = std::max(iv.start, plan.takeoff - 2.0 * (plan.takeoff - plan.crouch));
  for (int i = frame_at(run_up, iv.start, plan.fps) + 1; i < i0; ++i) {
    const double t = iv.start + i * h;
    Vec3 by = velocity_match(t, run_up, plan.takeoff, across, false);
    if (i > ic) by += velocity_match(t, plan.crouch, plan.takeoff, up, false);
    displace_on_planted_feet(m, poses[size_t(i)], by, t);
  }
  for (int i = i1 + 1; i < ia; ++i) {
    const double t = iv.start + i * h;
    displace_on_planted_feet(m, poses[size_t(i)],
                             velocity_match(t, plan.landing, plan.absorb, land_slope, true), t);
  }
  SampledFrames f;
  f.fps = plan.fps;
  f.start = iv.start;
  f.frame_count = n;
  f.groups = m.all_groups();
  for (const Pose& p : poses) {
    f.root.push_back(p.root);
    for (int b = 0; b < m.bodypart_count(); ++b) f.rotations.push_back(quat_log(p.rotations[b]));
  }
  const ClipPtr sampled = std::make_shared<const SampledPrimitive>(m, std::move(f));
  return make_trajectory(sampled, plan.takeoff, plan.landing, gravity);
}

}  // namespace shaker::motion
