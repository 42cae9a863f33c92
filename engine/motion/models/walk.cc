// walk (the model the thesis' prototype never built): along a path — a polyline of floor points,
// or a target with a facing — at a speed within the style's range, with a start from standing
// and a stop into standing at the goal. The style's gait (one cycle of a captured walk with
// run-off, motion/gait.h) is repeated and blended at its run-offs (thesis 5.2.2 step 5), bent
// onto the path (motion/walk_path.h: corners up to 50 degrees rounded into arcs) with its stride
// scaled so that the last step lands where the path ends, and blended in from the real pose and
// out into standing (motion/walk_pieces.h). Sharper corners, a path that starts off the actor's
// facing and a final facing are turned in place (steps inserted by the stance analyser). The
// footsteps of the gait become the plants, nailed where the feet strike, so nothing skates.
#include <algorithm>
#include <cmath>

#include "clip/composite.h"
#include "core/error.h"
#include "ik/position_constraints.h"
#include "motion/base_motion_blend.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/path_parameter.h"
#include "motion/walk_path.h"
#include "motion/walk_pieces.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "cycle", "repeat", "end"};
constexpr int kPlanted = 2;
constexpr double kPositionTolerance = 0.05;
constexpr double kFacingTolerance = 5.0 * kDegToRad;
constexpr double kTurnStep = 60.0 * kDegToRad;  // the most one turn in place turns
constexpr double kSkipTurn = 2.0 * kDegToRad;   // smaller turns are walked out, not stepped
constexpr double kReady = 0.1;                  // seconds from start to the first lift

MotionModelEntry make_entry();

const PreparedBaseMotion& cycle_of(const PreparedStyle& style) {
  return style.base_motions().front();
}

// The style's speeds (m/s): its `speed-min` and `speed-max` annotations, and its own.
struct SpeedRange {
  double min = 0.0, max = 0.0, natural = 0.0;
};

SpeedRange speeds(const PreparedStyle& style) {
  const BaseMotion& b = *cycle_of(style).source;
  const double period = key_time_seconds(b, "repeat") - key_time_seconds(b, "cycle");
  const double stride =
      glm::length(cycle_of(style).clip->translation(key_time_seconds(b, "repeat")) -
                  cycle_of(style).clip->translation(key_time_seconds(b, "cycle")));
  SpeedRange r;
  r.natural = stride / period;
  const Annotation* lo = b.find_annotation("speed-min");
  const Annotation* hi = b.find_annotation("speed-max");
  r.min = lo ? lo->values[0] : 0.8 * r.natural;
  r.max = hi ? hi->values[0] : 1.2 * r.natural;
  return r;
}

const ParameterSetting* setting(const ActionInputs& in, std::string_view name) {
  for (const ParameterSetting& s : in.settings) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// The path in the actor's frame: the target, else the path, explicit, else the style's default,
// else two metres straight ahead.
std::vector<Vec3> local_path(const ActionInputs& in, const ParameterDecl& path_decl) {
  if (const ParameterSetting* t = setting(in, "target"))
    return {{t->value.vector.x, 0.0, t->value.vector.z}};
  if (const ParameterSetting* p = setting(in, "path")) return p->value.path;
  if (const ParameterDefault* d = in.style->find_default("path"))
    return value_from_default(path_decl, *d).path;
  return {{0.0, 0.0, 2.0}};
}

// The facing (degrees, + left of the start's) along the path's last segment.
double path_facing(const ActionInputs& in) {
  const std::vector<Vec3> local = local_path(in, *find_decl(make_entry().parameters, "path"));
  Vec3 from(0.0);
  double facing = 0.0;
  for (const Vec3& p : local) {
    if (std::hypot(p.x - from.x, p.z - from.z) > 0.01) facing = segment_heading(from, p);
    from = p;
  }
  return facing / kDegToRad;
}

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
    Pose p;
    for (size_t j : members) {
      const ActionInvariant& inv = invariants[j];
      if (!inv.plant) continue;
      const TimeInterval s = invariant_seconds(inv, times);
      for (double t = s.start; t <= s.end + 1e-9; t += 1.0 / 60.0) {
        motion.pose(t, p);
        sum += world_point(m, p, inv.handle.bodypart, inv.handle.point) - inv.point;
        ++count;
      }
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
constexpr double kPlantKey = 1.0 / 7.5;
ClipPtr onto_plants(const CharacterModel& m, const ClipPtr& motion,
                    std::span<const ActionInvariant> invariants, std::span<const KeyTime> times) {
  std::vector<GoalKey> keys;
  const auto key_at = [&](double t) -> GoalKey& {
    for (GoalKey& k : keys) {
      if (std::abs(k.time - t) < 1e-6) return k;
    }
    keys.push_back({t, {}});
    return keys.back();
  };
  for (const ActionInvariant& inv : invariants) {
    if (!inv.plant) continue;
    const TimeInterval i = invariant_seconds(inv, times);
    const int n = std::max(1, int(std::ceil(i.duration() / kPlantKey)));
    for (int k = 0; k <= n; ++k) {
      const double t =
          motion->interval().clamp(std::round((i.start + i.duration() * k / n) * 240.0) / 240.0);
      key_at(t).constraints.push_back(std::make_shared<ik::NailConstraint>(
          ik::actor_point(m, inv.handle.handle), inv.point, 0));
    }
  }
  std::sort(keys.begin(), keys.end(),
            [](const GoalKey& a, const GoalKey& b) { return a.time < b.time; });
  GroupSet lower = group_bit(root_group(m));
  for (const char* foot : {"L_Foot", "R_Foot"})
    lower |= group_bit(m.bodypart(m.bodypart_index(foot)).group);
  return warp_to_goals(motion, keys, {}, lower).clip;
}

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
          std::max(0.0, world_point(m, m.rest_pose(), corners[i].bodypart, corners[i].point).y);
      for (const auto& [from, to] : off_flat(phases, foot, last_canonical)) {
        above.from = from;
        above.to = to;
        invariants.push_back(above);
      }
    }
  }
}

class Walk final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  ParameterValue model_default(const ParameterDecl& d, const ActionInputs& in) const override {
    ParameterValue v;
    if (d.name == "path") v.path = {{0.0, 0.0, 2.0}};
    if (d.name == "speed") v.number = speeds(*in.style).natural;
    if (d.name == "facing") v.number = path_facing(in);
    return v;
  }

  void validate_model(const ActionInputs& in, std::vector<Finding>& findings) const override {
    if (setting(in, "path") && setting(in, "target")) {
      findings.push_back({"target", "set either 'path' or 'target' (with 'facing'), not both"});
    }
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;
};

// The floor points (world) from the actor's origin, and the final facing (world radians).
struct Route {
  std::vector<Vec3> points;
  double facing = 0.0;
};

Route route_of(const ActionInputs& in, std::span<const BoundParameter> params) {
  const ActorFrame& f = in.start.frame;
  std::vector<Vec3> local = bound(params, "path").value.path;
  if (setting(in, "target")) {
    Vec3 t = bound(params, "target").value.vector;
    t.y = 0.0;
    local = {t};
  }
  Route r;
  r.points.push_back(f.origin);
  for (const Vec3& p : local) {
    const Vec3 w = f.to_world(p);
    if (std::hypot(w.x - r.points.back().x, w.z - r.points.back().z) > 0.01) r.points.push_back(w);
  }
  r.facing = f.facing + bound(params, "facing").value.number * kDegToRad;
  return r;
}

// Runs of points between the corners too sharp to round.
std::vector<std::vector<Vec3>> legs_of(const std::vector<Vec3>& points) {
  std::vector<std::vector<Vec3>> legs{{points.front()}};
  for (size_t i = 1; i < points.size(); ++i) {
    legs.back().push_back(points[i]);
    if (i + 1 < points.size()) {
      const double turn = wrap(segment_heading(points[i], points[i + 1]) -
                               segment_heading(points[i - 1], points[i]));
      if (std::abs(turn) > kMaxRoundedTurn) legs.push_back({points[i]});
    }
  }
  if (legs.back().size() < 2) legs.pop_back();
  return legs;
}

struct Performance {
  const CharacterModel* model;
  std::vector<WalkPiece> pieces;
  Pose pose;
  ActorFrame frame;
  double time;

  void add(WalkPiece p) {
    pose = p.end_pose;
    frame = p.end_frame;
    time = p.span.end;
    pieces.push_back(std::move(p));
  }
  // Turns in place to `facing` in steps of at most kTurnStep.
  void turn_to(double facing) {
    double left = wrap(facing - frame.facing);
    if (std::abs(left) <= kSkipTurn) return;
    const int steps = int(std::ceil(std::abs(left) / kTurnStep - 1e-9));
    for (int k = 0; k < steps; ++k) {
      const ActorFrame to{frame.origin, frame.facing + left / (steps - k)};
      left -= left / (steps - k);
      add(step_in_place(*model, pose, to, time));
    }
  }
};

MotionModelOutput Walk::run(const ActionInputs& in, std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  MotionModelOutput out;
  const SpeedRange range = speeds(*in.style);
  double speed = bound(params, "speed").value.number;
  if (speed < range.min || speed > range.max) {
    const double clamped = std::clamp(speed, range.min, range.max);
    out.reports.push_back("speed " + format_number(speed) + " m/s is beyond style '" +
                          in.style->name() + "' (" + format_number(range.min) + ".." +
                          format_number(range.max) + " m/s); clamped to " + format_number(clamped));
    speed = clamped;
  }
  const Route route = route_of(in, params);
  WalkSettings ws{&m, &cycle_of(*in.style), speed};
  Performance p{&m, {}, in.start.pose, in.start.frame, in.start.time};
  for (const std::vector<Vec3>& leg : legs_of(route.points)) {
    std::vector<Vec3> from_here = leg;
    from_here.front() = p.frame.origin;
    p.turn_to(segment_heading(from_here[0], from_here[1]));
    std::optional<WalkPiece> walked = walk_leg(ws, p.pose, p.frame, from_here, p.time);
    if (walked) {
      p.add(std::move(*walked));
    } else {  // too short for a step of the gait: stepped there
      p.add(step_in_place(m, p.pose, {leg.back(), p.frame.facing}, p.time));
    }
  }
  p.turn_to(route.facing);
  if (p.pieces.empty()) p.add(step_in_place(m, p.pose, p.frame, p.time));

  std::vector<CompositeSegment> segments;
  for (size_t i = 0; i < p.pieces.size(); ++i) {
    // Each piece ends a nanosecond early: abutting placements must not overlap by a rounding.
    const WalkPiece& w = p.pieces[i];
    const double end = i + 1 < p.pieces.size() ? w.span.end - 1e-9 : w.span.end;
    segments.emplace_back(w.clip, m.all_groups(), 0, TimeInterval{w.span.start, end});
  }
  out.motion = make_composite(m, std::move(segments));
  // The end on a frame at or after the last piece's end (the composite holds its last pose).
  const double end = in.start.time + std::ceil((p.time - in.start.time) * in.fps - 1e-6) / in.fps;
  out.key_times = {{"start", in.start.time},
                   {"ready", in.start.time + kReady},
                   {"planted", p.pieces.back().planted},
                   {"end", end}};
  snap_to_frames(out.key_times, in.start.time, in.fps);
  const auto canonical = [&](double t) {
    return seconds_to_canonical(
        out.key_times, std::clamp(t, out.key_times.front().seconds, out.key_times.back().seconds));
  };
  std::vector<FootPhase> phases;
  std::vector<std::pair<FootPhase, FootPlacement>> placed;
  for (const WalkPiece& w : p.pieces) {
    for (const TimedPhase& t : w.phases) {
      const FootPhase f{t.foot, t.state, canonical(t.from), canonical(t.to)};
      if (t.at) placed.push_back({f, *t.at});
      auto same = std::find_if(phases.rbegin(), phases.rend(),
                               [&](const FootPhase& q) { return q.foot == f.foot; });
      if (same != phases.rend() && same->state == f.state && same->to >= f.from - 1e-9) {
        same->to = f.to;  // one plant across two pieces
      } else {
        phases.push_back(f);
      }
    }
  }
  std::vector<FootPhase> clean;
  for (const FootPhase& f : phases) {
    if (f.to > f.from + 1e-9) clean.push_back(f);
  }
  out.invariants = footstep_invariants(m, *out.motion, out.key_times, clean);
  place_plants(m, placed, out.invariants);
  square_flat_plants(m, out.invariants);
  continue_plants(m, out.invariants);
  centre_stances(m, *out.motion, out.key_times, out.invariants);
  out.motion = onto_plants(m, out.motion, out.invariants, out.key_times);
  add_sole_clearance(m, double(out.key_times.size() - 1), clean, out.invariants);

  // Goals: each ball where standing in the end frame puts it, and the left foot (heel to ball)
  // along the final facing.
  for (const char* name : {"L_Foot.ball", "R_Foot.ball"}) {
    const Handle& h = m.handle(name);
    ActionGoal place;
    place.name = std::string(name) + " placed";
    place.handle = {name, h.bodypart, h.point};
    place.canonical = kPlanted;
    place.target = handle_position(m, p.pose, h);
    place.tolerance = kPositionTolerance;
    out.goals.push_back(place);
  }
  const Handle& heel = m.handle("L_Foot.heel");
  const Handle& ball = m.handle("L_Foot.ball");
  ActionGoal facing;
  facing.name = "facing";
  facing.kind = GoalKind::kDirection;
  facing.handle = {"L_Foot.heel", heel.bodypart, heel.point};
  facing.axis = glm::normalize(ball.point - heel.point);
  facing.canonical = kPlanted;
  facing.target = handle_position(m, p.pose, heel) +
                  ActorFrame{Vec3(0.0), route.facing}.direction_to_world({0.0, 0.0, 1.0});
  facing.tolerance = kFacingTolerance;
  out.goals.push_back(facing);
  out.brackets = {{double(kPlanted), m.all_groups()}};
  return out;
}

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "walk";
  e.summary = "walk along a path (or to a target and facing) with a start and a stop";
  e.requirements.motion_model = "walk";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  ParameterDecl path = declare("path", ParameterType::kPath, "m",
                               "floor points X,Z;X,Z;... in the actor's frame (x left, z "
                               "forward), walked through in order from where the actor stands");
  path.min_point = {-20.0, 0.0, -20.0};
  path.max_point = {20.0, 0.0, 20.0};
  path.max = 60.0;
  path.policy = RangePolicy::kRefuse;
  ParameterDecl target = declare("target", ParameterType::kPosition, "m",
                                 "instead of a path: the floor point to walk to (y is 0)");
  target.min_point = {-20.0, 0.0, -20.0};
  target.max_point = {20.0, 0.0, 20.0};
  target.policy = RangePolicy::kRefuse;
  ParameterDecl facing = declare("facing", ParameterType::kScalar, "deg",
                                 "the facing at the end, + to the left of the start's; free: "
                                 "along the path's last segment");
  facing.min = -180.0;
  facing.max = 180.0;
  ParameterDecl speed = declare("speed", ParameterType::kScalar, "m/s",
                                "along the path; then clamped to the style's range");
  speed.min = 0.3;
  speed.max = 2.5;
  e.parameters = {path, target, facing, speed};
  e.goals = {
      {"L_Foot.ball placed", GoalKind::kPosition,
       "the left ball where standing at the path's end puts it", "planted", kPositionTolerance},
      {"R_Foot.ball placed", GoalKind::kPosition,
       "the right ball where standing at the path's end puts it", "planted", kPositionTolerance},
      {"facing", GoalKind::kDirection, "the left foot, heel to ball, along the final facing",
       "planted", kFacingTolerance}};
  e.achieve_goal = "ready";
  e.release_goal = "planted";
  e.align_key_time = "cycle";
  e.factory = [] { return std::unique_ptr<MotionModel>(new Walk()); };
  return e;
}

}  // namespace

MotionModelEntry walk_model() { return make_entry(); }

}  // namespace shaker::motion
