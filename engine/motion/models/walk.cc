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
#include "clip/frame_cache.h"
#include "core/error.h"
#include "ik/position_constraints.h"
#include "motion/base_motion_blend.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/models/walk_plants.h"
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
  // The rough-cut is read at its frames by the toe rolls, the plants' keys and the constraint
  // engine: sampled once there.
  out.motion = make_frame_cache(make_composite(m, std::move(segments)), in.start.time, in.fps);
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
  out.motion = cap_toe_roll(m, out.motion, out.invariants, out.key_times, in.fps);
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
