#include "motion/walk_pieces.h"

#include <algorithm>
#include <cmath>

#include "clip/blend.h"
#include "clip/composite.h"
#include "clip/sampled_primitive.h"
#include "clip/time_warp.h"
#include "ik/position_constraints.h"
#include "ik/solver.h"
#include "motion/gait.h"
#include "motion/goal_warp.h"
#include "motion/stance.h"
#include "motion/walk_path.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

// Stride scales the bend accepts: beyond them the legs would be stretched or cramped too far.
constexpr double kMinStrideScale = 0.6, kMaxStrideScale = 1.4;
constexpr double kStandAfter = 0.4;  // seconds standing after the last foot lands
constexpr double kStepSeconds = 0.45, kTurnSettle = 0.3;

// A pose held over `interval` (and a second either side, so that a blend region at its ends lies
// inside it however its times round).
ClipPtr still(const CharacterModel& m, const Pose& p, const TimeInterval& interval) {
  const TimeInterval i{interval.start - 1.0, interval.end + 1.0};
  SampledFrames f;
  f.fps = 1.0 / std::max(i.duration(), 1e-3);
  f.start = i.start;
  f.frame_count = 2;
  f.groups = m.all_groups();
  for (int k = 0; k < 2; ++k) {
    f.root.push_back(p.root);
    for (int b = 0; b < m.bodypart_count(); ++b) f.rotations.push_back(quat_log(p.rotations[b]));
  }
  return std::make_shared<SampledPrimitive>(m, std::move(f));
}

Vec3 handle_at(const CharacterModel& m, const Pose& p, const std::string& name) {
  return handle_position(m, p, m.handle(name));
}

double rest_height(const CharacterModel& m, const std::string& handle) {
  return handle_at(m, m.rest_pose(), handle).y;
}

struct FootEvent {
  double time;
  FootState next;
};

// Phases from each foot's events (seconds, in order), every foot's last one running to `end`.
std::vector<TimedPhase> phases_from(const std::vector<std::pair<int, std::vector<FootEvent>>>& feet,
                                    double end) {
  std::vector<TimedPhase> out;
  for (const auto& [foot, ev] : feet) {
    for (size_t i = 0; i < ev.size(); ++i) {
      const double to = i + 1 < ev.size() ? ev[i + 1].time : end;
      if (to <= ev[i].time) continue;
      if (!out.empty() && out.back().foot == foot && out.back().state == ev[i].next) {
        out.back().to = to;
      } else {
        out.push_back(
            {.foot = foot, .state = ev[i].next, .from = ev[i].time, .to = to, .at = std::nullopt});
      }
    }
  }
  return out;
}

double ball_z(const CharacterModel& m, const Pose& p, int foot) {
  return handle_at(m, p, ball_handle(m, foot)).z;
}

// The blend of a standing pose and a stride moves the swinging foot as neither does: it drags
// low over the floor, and where the stride's foot slows for its strike while the blend still
// pulls it towards the stance's, it stops and lurches on. The foot is steered instead along a
// Hermite curve from where and how fast the blend has it at `from` to where and how fast it has
// it at `to`, lifted by kLift at the middle (the leg's IK at kSwingKeys instants, its
// displacement eased in and out). Four keys left the last fifth of a one-metre walk's final swing
// to the warp's easing, where the blend's foot stops and backs up before it lands (sweep: 0,1
// R_Foot.ball:35 2.16); five keys 1.50, six 1.49 (but the leisurely 0.6 m/s walk 1.90 -> 2.02),
// eight 1.46 (the five-metre walk 2.18 -> 2.20).
constexpr double kLift = 0.05;
constexpr int kSwingKeys = 5;

struct HandleMotion {
  Vec3 at{0.0}, velocity{0.0};
};

HandleMotion handle_motion(const Clip& motion, const std::string& h, double t, double dt) {
  const CharacterModel& m = motion.model();
  Pose a, b;
  motion.pose(t, a);
  motion.pose(t + dt, b);
  const Vec3 pa = handle_at(m, a, h), pb = handle_at(m, b, h);
  return {pa, (pb - pa) / dt};
}

ClipPtr steered_swing(const ClipPtr& motion, int foot, double from, double to) {
  const CharacterModel& m = motion->model();
  constexpr double kDt = 1.0 / 240.0;
  const double span = to - from;
  std::vector<GoalKey> keys;
  for (int k = 1; k <= kSwingKeys; ++k) keys.push_back({from + span * k / (kSwingKeys + 1), {}});
  for (const std::string& h : {ball_handle(m, foot), heel_handle(m, foot)}) {
    const HandleMotion a = handle_motion(*motion, h, from, kDt);
    const HandleMotion b = handle_motion(*motion, h, to - kDt, kDt);
    const Vec3 b_at = b.at + b.velocity * kDt;
    for (GoalKey& key : keys) {
      const double s = (key.time - from) / span, s2 = s * s, s3 = s2 * s;
      Vec3 at = (2 * s3 - 3 * s2 + 1) * a.at + (s3 - 2 * s2 + s) * span * a.velocity +
                (-2 * s3 + 3 * s2) * b_at + (s3 - s2) * span * b.velocity;
      at.y = std::max(at.y, rest_height(m, h)) + 4.0 * kLift * s * (1.0 - s);
      key.constraints.push_back(std::make_shared<ik::NailConstraint>(ik::actor_point(m, h), at, 0));
    }
  }
  const double zeros[] = {from, to};
  return warp_to_goals(motion, keys, zeros, group_bit(m.bodypart(foot).group)).clip;
}

}  // namespace

Pose standing_in(const CharacterModel& m, const ActorFrame& frame) {
  Pose p = m.rest_pose();
  p.root = frame.to_world(p.root);
  p.rotations[0] = frame.rotation() * p.rotations[0];
  return p;
}

std::optional<WalkPiece> walk_leg(const WalkSettings& s, const Pose& start, const ActorFrame& from,
                                  std::span<const Vec3> points, double t0) {
  const CharacterModel& m = *s.model;
  const auto path = std::make_shared<const FloorPath>(points, s.corner_radius);
  const double length = path->length();
  const int cycles = int(std::ceil(length / (kMinStrideScale * 0.5))) + 3;
  const Gait g = make_gait(*s.cycle, std::max(cycles, 4));
  const int left = m.bodypart_index("L_Foot"), right = m.bodypart_index("R_Foot");
  const auto next_event = [&](int foot, FootState state, double after) -> const GaitEvent* {
    for (const GaitEvent& e : g.events) {
      if (e.foot == foot && e.next == state && e.time > after + 1e-9) return &e;
    }
    return nullptr;
  };
  // The start: the right foot flat (its toe-strike), the left about to swing through.
  const GaitEvent* a = next_event(right, FootState::kFlat, g.first_cycle - 1e-6);
  if (!a) return std::nullopt;
  const double ua = a->time;
  const GaitEvent* hs = next_event(left, FootState::kHeelLock, ua);
  if (!hs) return std::nullopt;
  Pose pa;
  g.straight->pose(ua, pa);
  const Vec3 real_right = from.to_local(handle_at(m, start, ball_handle(m, right)));
  const Vec3 walk_right = handle_at(m, pa, ball_handle(m, right));
  const double lateral = real_right.x - walk_right.x;
  const double zr_a = pa.root.z, zf_a = walk_right.z;
  // The stop: a foot flat (its toe-strike) while the other swings in beside it; choose the one
  // whose stride scale, fitting the leg's length, is nearest 1.
  const GaitEvent* stop = nullptr;
  double best = 1e9, scale = 1.0;
  for (const GaitEvent& e : g.events) {
    if (e.next != FootState::kFlat || e.time < hs->time) continue;
    const int other = e.foot == left ? right : left;
    if (!next_event(other, FootState::kHeelLock, e.time)) continue;
    Pose pe;
    g.straight->pose(e.time, pe);
    const double rest_z = handle_at(m, m.rest_pose(), ball_handle(m, e.foot)).z;
    const double sigma =
        (length + rest_z - real_right.z + zf_a - zr_a - (ball_z(m, pe, e.foot) - pe.root.z)) /
        (pe.root.z - zr_a);
    if (!(sigma >= kMinStrideScale && sigma <= kMaxStrideScale)) continue;
    const double score = std::abs(std::log(sigma));
    if (score < best) best = score, stop = &e, scale = sigma;
  }
  if (!stop) return std::nullopt;
  const int support = stop->foot, swing = support == left ? right : left;
  const double uw1 = next_event(swing, FootState::kHeelLock, stop->time)->time;
  // Time: the gait's seconds scaled so the walk goes at the speed asked.
  const double tau = scale * g.stride / (s.speed * g.period);
  const auto at = [&](double u) { return t0 + (u - ua) * tau; };
  const TimeInterval op = g.straight->interval();
  const ClipPtr timed =
      make_time_warp(g.straight, {{op.start, at(op.start)}, {op.end, at(op.end)}});
  const double z_ref = zr_a - (real_right.z - zf_a + zr_a) / scale;
  const ClipPtr bent = make_path_bend(timed, path, {scale, z_ref, lateral});

  const double t_hs = at(hs->time), t_w0 = at(stop->time), t_w1 = at(uw1);
  const double t_end = t_w1 + kStandAfter;
  const ActorFrame goal{path->point(length), path->heading(length)};
  const Pose stand = standing_in(m, goal);
  // The support foot's last step is steered in the air onto its place in the standing pose, so
  // that it strikes there (and the swing foot lands there as the stop's blend ends).
  const GaitEvent* lift = nullptr;
  for (const GaitEvent& e : g.events) {
    if (e.foot == support && e.next == FootState::kFree && e.time < stop->time) lift = &e;
  }
  const GaitEvent* strike = nullptr;
  for (const GaitEvent& e : g.events) {
    if (e.foot == support && e.next == FootState::kHeelLock && e.time <= stop->time) strike = &e;
  }
  const std::string ball = ball_handle(m, support), heel = heel_handle(m, support);
  std::vector<GoalKey> keys;
  for (const GaitEvent* e : {strike, stop}) {
    if (!e || (!keys.empty() && at(e->time) <= keys.back().time + 1e-6)) continue;
    GoalKey key{at(e->time), {}};
    key.constraints.push_back(std::make_shared<ik::NailConstraint>(ik::actor_point(m, heel),
                                                                   handle_at(m, stand, heel), 0));
    // At the heel-strike the toes are still up: only the heel is placed.
    if (e == stop) {
      key.constraints.push_back(std::make_shared<ik::NailConstraint>(ik::actor_point(m, ball),
                                                                     handle_at(m, stand, ball), 0));
    }
    keys.push_back(std::move(key));
  }
  const double zero = lift && at(lift->time) > t0 ? at(lift->time) : t0;
  const double zeros[] = {zero};
  const ClipPtr steered =
      keys.empty() || zero >= keys.front().time - 1e-6
          ? bent
          : warp_to_goals(bent, keys, zeros, group_bit(m.bodypart(support).group)).clip;
  const ClipPtr started = steered_swing(
      make_blend(still(m, start, {t0, t_hs}), steered, {t0, t_hs, 0.0, 0.0}), left, t0, t_hs);
  const ClipPtr stopped =
      steered_swing(make_blend(started, still(m, stand, {t_w0, t_end}), {t_w0, t_w1, 0.0, 0.0}),
                    swing, t_w0, t_w1);

  // Footsteps: both feet flat at the start, the left lifting as the blend takes it; the gait's
  // events in between; the support foot flat from its strike to the end, the swing foot landing
  // flat beside it as the stop's blend ends.
  std::vector<std::pair<int, std::vector<FootEvent>>> feet = {{left, {}}, {right, {}}};
  for (auto& [foot, ev] : feet) {
    ev.push_back({t0, FootState::kFlat});
    if (foot == left) ev.push_back({t0, FootState::kFree});  // lifts as the blend takes it
    const double until = foot == support ? stop->time + 1e-9 : uw1 - 1e-9;
    for (const GaitEvent& e : g.events) {
      if (e.foot == foot && e.time > ua + 1e-9 && e.time < until)
        ev.push_back({at(e.time), e.next});
    }
    if (foot == swing) ev.push_back({t_w1, FootState::kFlat});
  }
  WalkPiece piece;
  piece.clip = stopped;
  piece.span = {t0, t_end};
  piece.planted = t_w1;
  piece.phases = phases_from(feet, t_end);
  piece.end_pose = stand;
  piece.end_frame = goal;
  return piece;
}

WalkPiece step_in_place(const CharacterModel& m, const Pose& start, const ActorFrame& to,
                        double t0) {
  const double t_steps = t0 + 2.0 * kStepSeconds, t_end = t_steps + kTurnSettle;
  const Pose stand = standing_in(m, to);
  // The upper body eases from where it is into standing; the root and legs stand at the new
  // place from the start, so that the stance analyser steps them there from the real stance.
  GroupSet lower = group_bit(root_group(m));
  const int left = m.bodypart_index("L_Foot"), right = m.bodypart_index("R_Foot");
  lower |= group_bit(m.bodypart(left).group) | group_bit(m.bodypart(right).group);
  const ClipPtr standing = still(m, stand, {t0, t_end});
  const ClipPtr upper = make_blend(still(m, start, {t0, t_end}), standing, {t0, t_steps, 0.0, 0.0});
  std::vector<CompositeSegment> segments;
  segments.emplace_back(standing, lower);
  segments.emplace_back(upper, m.all_groups() & ~lower);
  const ClipPtr motion = make_composite(m, std::move(segments));
  const std::vector<KeyTime> times = {{"start", t0}, {"steps", t_steps}, {"end", t_end}};
  const std::vector<FootPhase> flat = {{left, FootState::kFlat, 0.0, 2.0},
                                       {right, FootState::kFlat, 0.0, 2.0}};
  StanceOptions options;
  options.step_seconds = kStepSeconds;
  options.step_keys = 2;  // a turn's steps go far: keyed at a third and two thirds of the way
  const StanceFit fit = fit_stance(motion, times, flat, start, options);
  WalkPiece piece;
  piece.clip = fit.motion;
  piece.span = {t0, t_end};
  piece.planted = t_steps;
  const std::vector<FootPlacement> placed = measure_stance(m, stand);
  for (const FootPhase& p : fit.phases) {
    TimedPhase t{.foot = p.foot,
                 .state = p.state,
                 .from = canonical_to_seconds(times, p.from),
                 .to = canonical_to_seconds(times, p.to),
                 .at = std::nullopt};
    for (const FootPlacement& f : placed) {
      if (f.foot == p.foot && p.from > 0.0 && p.state != FootState::kFree) t.at = f;
    }
    piece.phases.push_back(t);
  }
  piece.end_pose = stand;
  piece.end_frame = to;
  return piece;
}

}  // namespace shaker::motion
