// foot-shuffle (thesis appendix B, 5.3.2.1): a few small shuffling steps that shift the actor up
// to half a metre in any direction on the floor and turn it up to 60 degrees. The base motions
// form a lattice over (displacement x, displacement z, turn), every one led by the left foot and
// annotated with its `displacement` and `turn`; a shuffle led by the right foot (to the right,
// or turning right) blends the mirrored lattice. The weights are trilinear (the thesis' planar
// Cartesian scheme, with the turn as a third axis): the root's path and the foot placements are
// linear in the lattice's parameters, so the blend ends exactly at the asked frame. Each foot's
// last plant is then put exactly where the new frame puts it by IK at its strike (a space-warp
// with zero displacement at start and end), and the footstep invariants keep every planted foot
// still. The next action starts from the rough-cut's last pose, standing at the new place.
#include <algorithm>
#include <cmath>

#include "clip/mirror.h"
#include "core/error.h"
#include "ik/position_constraints.h"
#include "motion/base_motion_blend.h"
#include "motion/base_motion_weights.h"
#include "motion/gesture.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/stance.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "ready", "planted", "end"};
constexpr int kPlanted = 2;
// Each ball within this of its new place at `planted`.
constexpr double kPlacementTolerance = 0.01;

MotionModelEntry make_entry();

// A base motion's lattice point: displacement x, z (m) and turn (degrees).
Vec3 lattice_point(const BaseMotion& b) {
  const Annotation* d = b.find_annotation("displacement");
  const Annotation* t = b.find_annotation("turn");
  return {d->values[0], d->values[2], t->values[0]};
}

// How far the style's lattice reaches: the radius of the disc inside its box, and its turn.
struct ShuffleRange {
  double radius = 0.0;  // m
  double turn = 0.0;    // degrees, either way
};

ShuffleRange range_of(const PreparedStyle& style) {
  Vec3 hi(0.0);
  for (const PreparedBaseMotion& b : style.base_motions()) {
    hi = glm::max(hi, glm::abs(lattice_point(*b.source)));
  }
  return {std::min(hi.x, hi.y), hi.z};
}

std::string metres(const Vec3& d) { return format_number(d.x) + ",0," + format_number(d.z); }

// The displacement moved into the style's disc and the turn into its range, each move reported.
void clamp_to_range(const PreparedStyle& style, Vec3& d, double& turn,
                    std::vector<std::string>& reports) {
  const ShuffleRange r = range_of(style);
  const double length = std::hypot(d.x, d.z);
  if (length > r.radius + 1e-6) {  // (a written 0.5 m may read 0.500000001)
    const Vec3 clamped = d * (r.radius / length);
    reports.push_back("displacement " + metres(d) + " (" + format_number(length) +
                      " m) is beyond the " + format_number(r.radius) + " m style '" + style.name() +
                      "' shuffles; clamped to " + metres(clamped));
    d = clamped;
  }
  if (std::abs(turn) > r.turn) {
    const double clamped = std::clamp(turn, -r.turn, r.turn);
    reports.push_back("turn " + format_number(turn) + " degrees is beyond the " +
                      format_number(r.turn) + " degrees style '" + style.name() +
                      "' turns; clamped to " + format_number(clamped));
    turn = clamped;
  }
}

// A foot's heel and ball at rest, in the actor's frame.
struct FootPoints {
  int foot = 0;
  Vec3 heel{0.0}, ball{0.0};
};

std::vector<FootPoints> rest_feet(const CharacterModel& m) {
  std::vector<FootPoints> out;
  for (const FootPlacement& p : measure_stance(m, m.rest_pose())) {
    out.push_back({p.foot, p.heel, p.ball});
  }
  return out;
}

// The seconds at which a foot's last plant begins (its final heel-strike and toe-strike), none
// when it never lifts.
std::vector<double> final_strikes(std::span<const FootPhase> phases, int foot,
                                  std::span<const KeyTime> times) {
  std::vector<double> out;
  for (const FootPhase& p : phases) {
    if (p.foot != foot) continue;
    if (p.state == FootState::kFree) {
      out.clear();
    } else if (p.from > 0.0) {
      out.push_back(canonical_to_seconds(times, p.from));
    }
  }
  return out;
}

class FootShuffle final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  ParameterValue model_default(const ParameterDecl&, const ActionInputs&) const override {
    return {};  // a shuffle in place, facing as before
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;
};

// Keys putting each foot, from its last strike on, exactly on its place in `to` (world); a foot
// still to strike is held where the motion has it.
std::vector<GoalKey> placement_keys(const CharacterModel& m, const Clip& motion,
                                    std::span<const FootPhase> phases,
                                    std::span<const KeyTime> times, const ActorFrame& to) {
  struct Strike {
    double time;
    FootPoints at;
  };
  std::vector<Strike> strikes;
  std::vector<double> when;
  for (const FootPoints& f : rest_feet(m)) {
    const FootPoints at{f.foot, to.to_world(f.heel), to.to_world(f.ball)};
    for (double t : final_strikes(phases, f.foot, times)) {
      strikes.push_back({t, at});
      if (std::find(when.begin(), when.end(), t) == when.end()) when.push_back(t);
    }
  }
  std::sort(when.begin(), when.end());
  std::vector<GoalKey> keys;
  for (double t : when) {
    GoalKey key{t, {}};
    Pose p;
    motion.pose(t, p);
    for (const FootPoints& f : rest_feet(m)) {
      const Strike* placed = nullptr;
      for (const Strike& s : strikes) {
        if (s.at.foot == f.foot && s.time <= t) placed = &s;
      }
      const std::string heel = heel_handle(m, f.foot), ball = ball_handle(m, f.foot);
      if (!placed) {
        const std::string_view held[] = {heel, ball};
        for (ik::ConstraintPtr& c : hold_handles(m, p, held)) key.constraints.push_back(c);
        continue;
      }
      key.constraints.push_back(
          std::make_shared<ik::NailConstraint>(ik::actor_point(m, heel), placed->at.heel, 0));
      key.constraints.push_back(
          std::make_shared<ik::NailConstraint>(ik::actor_point(m, ball), placed->at.ball, 0));
    }
    keys.push_back(std::move(key));
  }
  return keys;
}

MotionModelOutput FootShuffle::run(const ActionInputs& in,
                                   std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  const PreparedStyle& style = *in.style;
  MotionModelOutput out;
  Vec3 d = bound(params, "displacement").value.vector;
  d.y = 0.0;
  double turn = bound(params, "turn").value.number;
  clamp_to_range(style, d, turn, out.reports);

  // The lead foot is the one on the side the actor moves or turns to; the lattice is led by the
  // left, so a right lead blends its mirror image.
  const ShuffleRange r = range_of(style);
  const bool mirrored = d.x / r.radius + turn / r.turn < 0.0;
  const Vec3 query = mirrored ? Vec3(-d.x, d.z, -turn) : Vec3(d.x, d.z, turn);
  std::vector<Vec3> points;
  for (const PreparedBaseMotion& b : style.base_motions())
    points.push_back(lattice_point(*b.source));
  const std::vector<MotionWeight> weights = lattice_weights(points, query);
  std::vector<WeightedClip> inputs;
  for (const MotionWeight& w : weights) {
    const PreparedBaseMotion& b = style.base_motions()[w.index];
    inputs.push_back({mirrored ? make_mirror(b.clip) : b.clip, b.source->key_times, w.weight});
  }
  const BaseMotion& dominant = *style.base_motions()[weights.front().index].source;
  std::vector<KeyTime> times = blend_key_times(inputs, in.start.time);
  snap_to_frames(times, in.start.time, in.fps);
  const BlendedMotion blended = blend_base_motions(inputs, times);
  std::vector<FootPhase> phases = foot_phases(dominant);
  if (mirrored) phases = mirror_phases(m, phases);
  StanceFit stance =
      fit_stance(place_in_frame(blended.clip, in.start.frame), times, phases, in.start.pose);
  out.reports.insert(out.reports.end(), stance.notes.begin(), stance.notes.end());

  const ActorFrame to{in.start.frame.to_world(d), in.start.frame.facing + turn * kDegToRad};
  const std::vector<GoalKey> keys = placement_keys(m, *stance.motion, stance.phases, times, to);
  const double zeros[] = {times.front().seconds, times.back().seconds};
  const GoalWarp warped = warp_to_goals(stance.motion, keys, zeros, m.all_groups());

  out.motion = warped.clip;
  out.key_times = times;
  out.invariants = footstep_invariants(m, *out.motion, times, stance.phases, stance.overrides);
  for (const FootPoints& f : rest_feet(m)) {
    const std::string ball = ball_handle(m, f.foot);
    const Handle& h = m.handle(ball);
    ActionGoal goal;
    goal.name = ball + " placed";
    goal.handle = {ball, h.bodypart, h.point};
    goal.canonical = kPlanted;
    goal.target = to.to_world(f.ball);
    goal.tolerance = kPlacementTolerance;
    out.goals.push_back(goal);
  }
  out.brackets = {{double(kPlanted), m.all_groups()}};
  if (!warped.solved) out.reports.push_back("the IK did not place every foot at its strike");
  return out;
}

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "foot-shuffle";
  e.summary = "a few small steps that shift the actor on the floor and turn it";
  e.requirements.motion_model = "foot-shuffle";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  e.requirements.annotations = {{"displacement", AnnotationShape::kVector},
                                {"turn", AnnotationShape::kScalar}};
  ParameterDecl displacement =
      declare("displacement", ParameterType::kPosition, "m",
              "where the actor ends up (x left, z forward in its frame; y is 0), at most the "
              "style's reach (0.5 m) in any direction");
  displacement.min_point = {-0.5, 0.0, -0.5};
  displacement.max_point = {0.5, 0.0, 0.5};
  ParameterDecl turn = declare("turn", ParameterType::kScalar, "deg",
                               "how far the actor turns, + to its left (counter-clockwise)");
  turn.min = -60.0;
  turn.max = 60.0;
  e.parameters = {displacement, turn};
  e.goals = {{"L_Foot.ball placed", GoalKind::kPosition, "the left ball at its new place",
              "planted", kPlacementTolerance},
             {"R_Foot.ball placed", GoalKind::kPosition, "the right ball at its new place",
              "planted", kPlacementTolerance}};
  e.achieve_goal = "ready";
  e.release_goal = "planted";
  e.align_key_time = "start";
  e.factory = [] { return std::unique_ptr<MotionModel>(new FootShuffle()); };
  return e;
}

}  // namespace

MotionModelEntry foot_shuffle_model() { return make_entry(); }

}  // namespace shaker::motion
