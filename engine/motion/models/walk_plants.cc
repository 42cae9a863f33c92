#include "motion/models/walk_plants.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "clip/space_warp.h"
#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "ik/solver.h"
#include "motion/goal_warp.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

// Keys inside a plant every four frames (onto_plants).
constexpr double kPlantKey = 1.0 / 7.5;

// The soles' corners (of the foot's box and the toes' box, at the bottom) stay above the floor
// all through the walk, as high as they stand at rest: a foot rolling onto its heel, blended
// between a stride and standing, or swinging low would otherwise dip an edge into it.
// While a foot is flat its nails and toes hold the sole level at its rest height, so the corners
// are kept only between its flat phases: fewer rows in every frame's IK.
std::vector<std::pair<double, double>> off_flat(std::span<const FootPhase> phases, int foot,
                                                double last_canonical) {
  std::vector<std::pair<double, double>> out;
  double from = 0.0;
  for (const FootPhase& f : phases) {  // each foot's phases in time order
    if (f.foot != foot || f.state != FootState::kFlat) continue;
    if (f.from > from + 1e-9) out.push_back({from, f.from});
    from = std::max(from, f.to);
  }
  if (last_canonical > from + 1e-9) out.push_back({from, last_canonical});
  return out;
}

// Per member of a stance, where the rough-cut has its nailed handle (minus the nail's point) at
// 60 Hz over its plant (none for a member that is not a plant). The plants sharing an interval
// (a flat foot's heel and ball) are sampled at the same instants: each pose is evaluated once.
std::vector<std::vector<Vec3>> plant_offsets(const CharacterModel& m, const Clip& motion,
                                             std::span<const KeyTime> times,
                                             std::span<const ActionInvariant> invariants,
                                             std::span<const size_t> members) {
  std::vector<std::vector<Vec3>> out(members.size());
  std::vector<char> sampled(members.size(), 0);
  Pose p;
  for (size_t a = 0; a < members.size(); ++a) {
    if (!invariants[members[a]].plant || sampled[a]) continue;
    const TimeInterval s = invariant_seconds(invariants[members[a]], times);
    std::vector<size_t> sharing;
    for (size_t b = a; b < members.size(); ++b) {
      const ActionInvariant& inv = invariants[members[b]];
      const TimeInterval sb = invariant_seconds(inv, times);
      if (!inv.plant || sampled[b] || sb.start != s.start || sb.end != s.end) continue;
      sampled[b] = 1;
      sharing.push_back(b);
    }
    // Only the chains up to the plants' handles: the rest of the pose is never read.
    GroupSet chains = kNoGroups;
    for (size_t b : sharing) chains |= ik::chain_groups(m, invariants[members[b]].handle.bodypart);
    for (double t = s.start; t <= s.end + 1e-9; t += 1.0 / 60.0) {
      motion.evaluate(t, chains & motion.defined_groups(t), p);
      for (size_t b : sharing) {
        const ActionInvariant& inv = invariants[members[b]];
        out[b].push_back(world_point(m, p, inv.handle.bodypart, inv.handle.point) - inv.point);
      }
    }
  }
  return out;
}

// A toe-lock's ball plant: the foot's heel kept above the floor over the same interval.
bool is_toe_lock(const CharacterModel& m, std::span<const ActionInvariant> invariants,
                 const ActionInvariant& plant) {
  const int foot = plant.handle.bodypart;
  if (!plant.plant || plant.handle.handle != ball_handle(m, foot)) return false;
  for (const ActionInvariant& inv : invariants) {
    if (inv.kind == InvariantKind::kAboveFloor && inv.handle.handle == heel_handle(m, foot) &&
        std::abs(inv.from - plant.from) < 1e-9 && std::abs(inv.to - plant.to) < 1e-9)
      return true;
  }
  return false;
}

// The capture's toe-off rolls the foot 48-67 degrees over its ball; the toes' hinge bends 45. A
// pitch past kToeRollFrom is eased (tanh) into at most kToeRollCap, a margin under the hinge, so
// that the clean-up's toes lie flat without un-rolling the foot.
constexpr double kToeRollFrom = 32.0 * kDegToRad, kToeRollCap = 42.0 * kDegToRad;
// Seconds over which cap_toe_roll's displacement eases in before a capped run (from no earlier
// than its toe-lock's start, the heel-off) and out after it. Measured over the sweep and
// scenes/walk.toml (sweep worst / scene): 0.2 3.00 / 1.91; 0.25 from anywhere 2.16 / 2.63
// (R_Foot.heel in the leisurely walk's start); 0.3 from the heel-off 4.38 / 1.90 (a walk's first
// toe-off, R_Foot.heel:7); 0.35 from the heel-off 2.18 / 1.90.
constexpr double kRollEase = 0.35;

double capped_roll(double pitch) {
  if (pitch <= kToeRollFrom) return pitch;
  const double span = kToeRollCap - kToeRollFrom;
  return kToeRollFrom + span * std::tanh((pitch - kToeRollFrom) / span);
}

// Where the heel of a toe-lock's foot goes with the foot rolled back about its ball (nailed at
// `ball`) to its capped pitch, from how the rough-cut has it in `p`; none where it is not capped.
std::optional<Vec3> capped_heel(const CharacterModel& m, const Pose& p, int foot,
                                const Vec3& ball) {
  std::vector<Transform> world(size_t(m.bodypart_count()));
  world_transforms(m, p, world);
  const Vec3 ahead = world[foot].rotation * Vec3(0.0, 0.0, 1.0);
  const double level = std::hypot(ahead.x, ahead.z);
  const double pitch = std::atan2(-ahead.y, level);  // + nose down: the heel up
  const Vec3 rough_ball = world_point(m, p, foot, m.handle(ball_handle(m, foot)).point);
  const Vec3 rough_heel = world_point(m, p, foot, m.handle(heel_handle(m, foot)).point);
  if (level < 1e-6 || capped_roll(pitch) > pitch - 1e-4) return std::nullopt;
  // The hinge's axis, level and across the foot's heading (+ rolls the nose down).
  const Vec3 across = Vec3(ahead.z, 0.0, -ahead.x) / level;
  const Quat back = axis_angle(across, capped_roll(pitch) - pitch);
  return ball + back * (rough_heel - rough_ball);
}

}  // namespace

// Plants whose place a piece gave (a step in place) put there.
void place_plants(const CharacterModel& m,
                  std::span<const std::pair<FootPhase, FootPlacement>> placed,
                  std::vector<ActionInvariant>& invariants) {
  for (const auto& [phase, at] : placed) {
    for (ActionInvariant& inv : invariants) {
      if (std::abs(inv.from - phase.from) > 1e-9) continue;
      const double y = inv.point.y;
      if (inv.plant && inv.handle.handle == heel_handle(m, phase.foot)) inv.point = at.heel;
      if (inv.plant && inv.handle.handle == ball_handle(m, phase.foot)) inv.point = at.ball;
      if (inv.plant) inv.point.y = y;
      if (inv.kind == InvariantKind::kOrientation && inv.handle.bodypart == toes_of(m, phase.foot))
        inv.orientation = axis_angle({0.0, 1.0, 0.0}, at.heading);
    }
  }
}

// A flat foot's nails and toes' heading, read from the rough-cut at the toe-strike where the sole
// is not yet level, disagree by up to a millimetre with a rigid foot (the toes are a hinge, so
// their heading is the foot's): no pose meets them, and the clean-up's IK runs to its stall at
// every flat frame and jitters there. The ball is put at the heel's rest distance along the
// heel-to-ball heading, and the toes face along it.
void square_flat_plants(const CharacterModel& m, std::vector<ActionInvariant>& invariants) {
  for (ActionInvariant& heel : invariants) {
    if (!heel.plant || heel.handle.handle != heel_handle(m, heel.handle.bodypart)) continue;
    const int foot = heel.handle.bodypart, toes = toes_of(m, foot);
    ActionInvariant* ball = nullptr;
    ActionInvariant* flat = nullptr;
    for (ActionInvariant& other : invariants) {
      if (std::abs(other.from - heel.from) > 1e-9 || std::abs(other.to - heel.to) > 1e-9) continue;
      if (other.plant && other.handle.handle == ball_handle(m, foot)) ball = &other;
      if (other.kind == InvariantKind::kOrientation && other.handle.bodypart == toes) flat = &other;
    }
    if (!ball || !flat) continue;  // a heel-lock
    const Vec3 rest = handle_position(m, m.rest_pose(), m.handle(ball->handle.handle)) -
                      handle_position(m, m.rest_pose(), m.handle(heel.handle.handle));
    const double along = std::hypot(ball->point.x - heel.point.x, ball->point.z - heel.point.z);
    if (along < 1e-6) continue;
    const double h = std::atan2(ball->point.x - heel.point.x, ball->point.z - heel.point.z);
    const double reach = std::hypot(rest.x, rest.z);
    ball->point.x = heel.point.x + reach * std::sin(h);
    ball->point.z = heel.point.z + reach * std::cos(h);
    flat->orientation = axis_angle({0.0, 1.0, 0.0}, h - std::atan2(rest.x, rest.z));
  }
}

// A plant that continues the foot's previous one (a heel-lock becoming flat, flat becoming a
// toe-lock) keeps the handle the two share where it was: the later phase's points, read from the
// rough-cut where the stride's scaling lets the foot creep, are moved with it, so that nothing
// jumps where one phase hands over to the next.
void continue_plants(const CharacterModel& m, std::vector<ActionInvariant>& invariants) {
  const auto toes_of_foot = [&](int foot) { return toes_of(m, foot); };
  for (ActionInvariant& now : invariants) {
    if (!now.plant) continue;
    const ActionInvariant* before = nullptr;
    for (const ActionInvariant& b : invariants) {
      if (b.plant && b.handle.handle == now.handle.handle && std::abs(b.to - now.from) < 1e-9)
        before = &b;
    }
    if (!before) continue;
    const Vec3 shift = before->point - now.point;
    for (ActionInvariant& same : invariants) {
      if (same.plant && same.handle.bodypart == now.handle.bodypart &&
          std::abs(same.from - now.from) < 1e-9 && &same != before)
        same.point += Vec3(shift.x, 0.0, shift.z);
    }
    // The toes keep their heading too (an orientation on the foot's Toes, same instants).
    const ActionInvariant* toes_before = nullptr;
    for (const ActionInvariant& b : invariants) {
      if (b.kind == InvariantKind::kOrientation && std::abs(b.to - now.from) < 1e-9 &&
          b.handle.bodypart == toes_of_foot(now.handle.bodypart))
        toes_before = &b;
    }
    for (ActionInvariant& same : invariants) {
      if (toes_before && same.kind == InvariantKind::kOrientation &&
          std::abs(same.from - now.from) < 1e-9 &&
          same.handle.bodypart == toes_before->handle.bodypart)
        same.orientation = toes_before->orientation;
    }
  }
}

// A stance of the gait (a foot's chain of heel-lock, flat and toe-lock) is nailed where the
// rough-cut has the foot at its strike, but the stride's scaling lets the rough-cut's foot creep
// on from there (up to ~9 cm by the lift-off): held back that far, the leg cannot reach and the
// clean-up pulls the root back, which leaps forward when the foot lets go. Each stance between
// the walk's first and last (where the actor stands) is moved to the mean of where the rough-cut
// has its nailed handles, halving the largest correction.
void centre_stances(const CharacterModel& m, const Clip& motion, std::span<const KeyTime> times,
                    std::vector<ActionInvariant>& invariants) {
  const double last = double(times.size() - 1);
  std::vector<char> done(invariants.size(), 0);
  for (size_t i = 0; i < invariants.size(); ++i) {
    if (!invariants[i].plant || done[i]) continue;
    // The stance: every plant of this foot chained to this one.
    const int foot = invariants[i].handle.bodypart;
    double from = invariants[i].from, to = invariants[i].to;
    for (bool grew = true; grew;) {
      grew = false;
      for (const ActionInvariant& inv : invariants) {
        if (!inv.plant || inv.handle.bodypart != foot) continue;
        if (inv.to >= from - 1e-9 && inv.from < from - 1e-9) from = inv.from, grew = true;
        if (inv.from <= to + 1e-9 && inv.to > to + 1e-9) to = inv.to, grew = true;
      }
    }
    std::vector<size_t> members;
    for (size_t j = 0; j < invariants.size(); ++j) {
      const ActionInvariant& inv = invariants[j];
      const bool on_foot =
          inv.handle.bodypart == foot ||
          (inv.kind == InvariantKind::kOrientation && inv.handle.bodypart == toes_of(m, foot));
      if (on_foot && inv.from >= from - 1e-9 && inv.to <= to + 1e-9) members.push_back(j);
    }
    for (size_t j : members) done[j] = 1;
    if (from <= 1e-9 || to >= last - 1e-9) continue;  // where the actor stands
    Vec3 sum(0.0);
    int count = 0;
    for (const std::vector<Vec3>& offsets : plant_offsets(m, motion, times, invariants, members)) {
      for (const Vec3& d : offsets) sum += d;
      count += int(offsets.size());
    }
    if (count == 0) continue;
    for (size_t j : members) {
      if (invariants[j].plant) invariants[j].point += Vec3(sum.x / count, 0.0, sum.z / count);
    }
  }
}

// The rough-cut's feet put onto their plants (thesis 5.2.2.2, IK poses at key times through a
// space-warp of the root and legs): keyed at each plant's ends and every kPlantKey seconds inside
// it, so that the constraint engine's corrections stay small and a foot rolls off its plant from
// where the plant held it. Keys a frame apart made the warp follow each frame's IK, the root's
// jumps where the other foot's keys (at other times) solve without it included: at four frames
// apart the warp is smooth and the per-frame clean-up meets the nails in between (sweep's worst
// pop 10.5 -> 3.3, a third of the IK solves).
// Measured, not kept (walkpop8): each key holding every plant active at its time, the toes' flat
// orientations and the soles' corners of its legs (the clean-up's rows there), keyed every six
// frames, took `act walk speed=0.8 path=0,3` from 2.72 to 1.65 and the sweep's cases over 2 from
// 4 to 2 (worst 2.24 -> 2.31), but scenes/walk.toml's from 1.89 to 2.58 (L_Hand.fingertip) and a
// throw's sweep over 3; every four frames, 2.49-2.51 over the sweep. The toes alone in the keys:
// 2.86 (default 90-degree arc, R_Foot.heel:67); the nails alone: 2.77 (speed 0.8).
ClipPtr onto_plants(const CharacterModel& m, const ClipPtr& motion,
                    std::span<const ActionInvariant> invariants, std::span<const KeyTime> times,
                    PlantKeying keying) {
  struct PlantKey {
    double time;
    GroupSet groups;  // the root's and the planted legs'
    std::vector<ik::ConstraintPtr> nails;
  };
  std::vector<PlantKey> keys;
  GroupSet every_key = group_bit(root_group(m));  // the groups each key moves
  if (keying == PlantKeying::kBothLegs) {
    for (const char* foot : {"L_Foot", "R_Foot"})
      every_key |= group_bit(m.bodypart(m.bodypart_index(foot)).group);
  }
  const auto key_at = [&](double t) -> PlantKey& {
    for (PlantKey& k : keys) {
      if (std::abs(k.time - t) < 1e-6) return k;
    }
    keys.push_back({t, every_key, {}});
    return keys.back();
  };
  for (const ActionInvariant& inv : invariants) {
    if (!inv.plant) continue;
    const TimeInterval i = invariant_seconds(inv, times);
    const int n = std::max(1, int(std::ceil(i.duration() / kPlantKey)));
    for (int k = 0; k <= n; ++k) {
      const double t =
          motion->interval().clamp(std::round((i.start + i.duration() * k / n) * 240.0) / 240.0);
      PlantKey& key = key_at(t);
      key.groups |= group_bit(m.bodypart(inv.handle.bodypart).group);
      key.nails.push_back(std::make_shared<ik::NailConstraint>(
          ik::actor_point(m, inv.handle.handle), inv.point, 0));
    }
  }
  std::sort(keys.begin(), keys.end(),
            [](const PlantKey& a, const PlantKey& b) { return a.time < b.time; });
  // A leg is keyed only where its foot is planted: keyed at the other foot's keys too, a
  // swinging leg's displacement was pulled back to the rough-cut's there, a frame or two after
  // its lift-off, and the foot leapt (15 cm in a frame on a curve).
  ik::Solver solver;
  SpaceWarpKeys warp;
  Pose p;
  for (const PlantKey& k : keys) {
    motion->pose(k.time, p);
    const Pose reference = p;
    ik::IkActor actor{&m, p, &reference, ik::live_dofs(m, k.groups)};
    solver.solve(std::span(&actor, 1), k.nails, k.time);
    warp.pose(m, k.time, actor.pose, k.groups, WarpTangents::kClamped);
  }
  return warp.empty() ? motion : make_space_warp(motion, warp);
}

namespace {

// A toe-lock's frame whose roll cap_toe_roll capped: the root and legs solved there.
struct Capped {
  double time;
  GroupSet groups;
  Pose pose;
  double from;  // the toe-lock's start
  int foot;
  Vec3 ball;  // the toe-lock's plant
};

// The frames from a capped run's ease-in zero (`before`) to its first frame `c`, where the ease
// reaches back to the toe-lock's heel-off: the root's displacement at `c` eased in (s^2 (3 - 2s)),
// the legs solved to keep the feet where the rough-cut has them (the toe-lock's foot moved by as
// much of its way to the plant). Eased as a whole pose, the legs' un-roll sank the foot, still flat
// at the zero, 1 cm into the floor; the clean-up held it level and let go (the five-metre walk's
// first toe-off, R_Foot.heel:12, 2.19 -> 1.73). Measured, not kept: at every run, the slow walk's
// long toe-locks (heel already up at the zero) jittered the clean-up's root 2 mm (speed 0.8
// 1.94 -> 2.03, R_Foot.heel:72).
void ease_in_root(const CharacterModel& m, const Clip& motion, const Capped& c, double before,
                  double fps, ik::Solver& solver, SpaceWarpKeys& warp) {
  Pose rough, p;
  motion.pose(c.time, rough);
  const Vec3 to_plant = c.ball - handle_position(m, rough, m.handle(ball_handle(m, c.foot)));
  const int other = m.bodypart(c.foot).mirror;
  const GroupSet legs = group_bit(m.bodypart(c.foot).group) | group_bit(m.bodypart(other).group);
  for (double t = c.time - 1.0 / fps; t > before + 0.5 / fps; t -= 1.0 / fps) {
    const double s = (t - before) / (c.time - before), w = s * s * (3.0 - 2.0 * s);
    motion.pose(t, p);
    const Pose reference = p;
    p.root += w * (c.pose.root - rough.root);
    for (int b = 0; b < m.bodypart_count(); ++b) {
      if (m.bodypart(b).group != root_group(m)) continue;
      const Quat d = c.pose.rotations[b] * glm::conjugate(rough.rotations[b]);
      p.rotations[b] = slerp(identity_quat(), d, w) * p.rotations[b];
    }
    std::vector<ik::ConstraintPtr> nails;
    for (const std::string& h : {ball_handle(m, c.foot), heel_handle(m, c.foot)}) {
      Vec3 at = handle_position(m, reference, m.handle(h)) + w * to_plant;
      at.y = std::max(at.y, handle_position(m, m.rest_pose(), m.handle(h)).y);
      nails.push_back(std::make_shared<ik::NailConstraint>(ik::actor_point(m, h), at, 0));
    }
    for (const std::string& h : {heel_handle(m, other), ball_handle(m, other)}) {
      nails.push_back(std::make_shared<ik::NailConstraint>(
          ik::actor_point(m, h), handle_position(m, reference, m.handle(h)), 0));
    }
    ik::IkActor actor{&m, p, &reference, ik::live_dofs(m, legs)};
    solver.solve(std::span(&actor, 1), nails, t);
    warp.pose(m, t, actor.pose, c.groups, WarpTangents::kSmooth);
  }
}

}  // namespace

// The capture's toe-off rolls the foot past what the toes' hinge lets them lie flat at, fastest in
// the last frames before the lift-off (up to 17 degrees a frame): the clean-up's key at the
// toe-lock's last frame un-rolled the foot to the hinge's 45 and pulled the root back 12-16 mm
// for that frame alone, which sprang forward at the next (issue 12's walk pops). At each frame of
// a toe-lock where the rough-cut's roll is capped, the root and legs are solved with the ball on
// its plant, the heel (at a lower priority) where the capped roll has it and the other foot where
// the rough-cut has it; the displacement eases in and out over kRollEase either side, before
// onto_plants nails the feet. Measured, not kept: the heel nailed at onto_plants' own keys
// (every four frames) missed the last frames' roll and the root jumped between those keys and the
// other foot's (leisurely sweep 2.24 -> 6.1); the leg alone cannot un-roll (the toe-off leg is at
// full stretch), the act case 2.72 -> 8.2.
ClipPtr cap_toe_roll(const CharacterModel& m, const ClipPtr& motion,
                     std::span<const ActionInvariant> invariants, std::span<const KeyTime> times,
                     double fps) {
  ik::Solver solver;
  std::vector<Capped> capped;
  Pose p;
  const double origin = times.front().seconds;
  const GroupSet root = group_bit(root_group(m));
  for (const ActionInvariant& inv : invariants) {
    if (!is_toe_lock(m, invariants, inv)) continue;
    const int foot = inv.handle.bodypart;
    const int other = m.bodypart(foot).mirror;
    const GroupSet groups =
        root | group_bit(m.bodypart(foot).group) | group_bit(m.bodypart(other).group);
    const TimeInterval i = invariant_seconds(inv, times);
    const ik::ConstraintPtr ball =
        std::make_shared<ik::NailConstraint>(ik::actor_point(m, inv.handle.handle), inv.point, 0);
    for (int f = int(std::ceil((i.start - origin) * fps - 1e-6)); origin + f / fps <= i.end + 1e-9;
         ++f) {
      const double t = origin + f / fps;
      motion->pose(t, p);
      const std::optional<Vec3> heel = capped_heel(m, p, foot, inv.point);
      if (!heel) continue;
      std::vector<ik::ConstraintPtr> nails = {
          ball,
          std::make_shared<ik::NailConstraint>(ik::actor_point(m, heel_handle(m, foot)), *heel, 1)};
      for (const std::string& h : {heel_handle(m, other), ball_handle(m, other)}) {
        nails.push_back(std::make_shared<ik::NailConstraint>(
            ik::actor_point(m, h), handle_position(m, p, m.handle(h)), 0));
      }
      const Pose reference = p;
      ik::IkActor actor{&m, p, &reference, ik::live_dofs(m, groups)};
      solver.solve(std::span(&actor, 1), nails, t);
      capped.push_back({.time = t,
                        .groups = groups,
                        .pose = actor.pose,
                        .from = i.start,
                        .foot = foot,
                        .ball = inv.point});
    }
  }
  if (capped.empty()) return motion;
  std::sort(capped.begin(), capped.end(),
            [](const Capped& x, const Capped& y) { return x.time < y.time; });
  SpaceWarpKeys warp;
  const TimeInterval span = motion->interval();
  for (size_t k = 0; k < capped.size(); ++k) {
    const Capped& c = capped[k];
    warp.pose(m, c.time, c.pose, c.groups, WarpTangents::kSmooth);
    // Zeros kRollEase before a run of capped frames and after it, unless another run is nearer.
    const bool run_starts = k == 0 || capped[k - 1].time < c.time - 1.5 / fps;
    const bool run_ends = k + 1 == capped.size() || capped[k + 1].time > c.time + 1.5 / fps;
    const double before = std::max({c.time - kRollEase, span.start, c.from}),
                 after = std::min(c.time + kRollEase, span.end);
    if (run_starts && before < c.time - 1e-6 &&
        (k == 0 || capped[k - 1].time + kRollEase < before - 1e-6)) {
      warp.zero(m, before, c.groups, WarpTangents::kSmooth);
      if (before <= c.from + 1e-6) ease_in_root(m, *motion, c, before, fps, solver, warp);
    }
    if (run_ends && after > c.time + 1e-6 &&
        (k + 1 == capped.size() || capped[k + 1].time - kRollEase > after + 1e-6))
      warp.zero(m, after, c.groups, WarpTangents::kSmooth);
  }
  return make_space_warp(motion, warp);
}

// Toes flat on the floor (held there by the ball's nail and their orientation) put their corners
// on their rest heights, within the half-planes' 1 mm margin: the rows bound there, redundant
// with the nail, and stalled the clean-up's IK where a foot rolls onto its ball or down from its
// heel (a quarter of the walk's IK). Their bound lies kSoleSlack lower, so flat toes leave them
// inactive. The foot's own corners (at the floor at rest) keep theirs: slack there too halved the
// walk's IK again but let the soles 1.5 mm into the floor and raised the pop ratio of the
// scenes' walks (reach-while-walking 1.78 -> 2.26).
constexpr double kSoleSlack = 0.0015;

void add_sole_clearance(const CharacterModel& m, double last_canonical,
                        std::span<const FootPhase> phases,
                        std::vector<ActionInvariant>& invariants) {
  for (const char* name : {"L_Foot", "R_Foot"}) {
    const int foot = m.bodypart_index(name), toes = toes_of(m, foot);
    std::vector<BodyPoint> corners;
    for (int part : {foot, toes}) {
      const Shape& box = m.bodypart(part).shape;
      const Vec3 lo = box.centre - 0.5 * box.extent;  // a box's extent is its full size
      const Vec3 hi = box.centre + 0.5 * box.extent;
      for (double x : {lo.x, hi.x}) {
        for (double z : {lo.z, hi.z}) {
          corners.push_back({m.bodypart(part).name + ".sole", part, {x, lo.y, z}});
        }
      }
    }
    for (size_t i = 0; i < corners.size(); ++i) {
      ActionInvariant above;
      above.name = corners[i].handle + "-" + std::to_string(i + 1) + " above the floor";
      above.kind = InvariantKind::kAboveFloor;
      above.handle = corners[i];
      above.point.y =
          std::max(0.0, world_point(m, m.rest_pose(), corners[i].bodypart, corners[i].point).y) -
          (corners[i].bodypart == toes ? kSoleSlack : 0.0);
      for (const auto& [from, to] : off_flat(phases, foot, last_canonical)) {
        above.from = from;
        above.to = to;
        invariants.push_back(above);
      }
    }
  }
}

}  // namespace shaker::motion
