// peer (thesis appendix B, 5.3.2.1): look at a target — a point, another actor's handle or a
// rigid body — with the eyes, head and upper body, hold the gaze, and look away. The base motions
// form a lattice over gaze directions, each annotated with the point its eyes look at at `look`;
// the target's direction (azimuth and elevation seen from the eyes at rest, distance ignored) gives
// their weights by bilinear interpolation over the angles (the thesis' angular scheme), the blend
// is deformed by IK at look and away so that Head.eyes +Z points exactly at the target, and an aim
// invariant holds the gaze between the two. Beyond the lattice's angles the target is clamped to
// the nearest direction the style can look along, and the clamp reported.
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "ik/orientation_constraints.h"
#include "ik/position_constraints.h"
#include "motion/base_motion_blend.h"
#include "motion/base_motion_weights.h"
#include "motion/gesture.h"
#include "motion/goal_warp.h"
#include "motion/models/models.h"
#include "motion/stance.h"
#include "motion/target_parameter.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "look", "away", "end"};
constexpr int kLook = 1, kAway = 2;
// The gaze within this of the target at look (issue 11's goal).
constexpr double kGazeTolerance = 3.0 * kDegToRad;
// Closer than this to the eyes a target gives no direction worth turning the head for.
constexpr double kMinDistance = 0.25;
constexpr double kAngleSlack = 2e-4;  // radians

MotionModelEntry make_entry();

// The eyes at rest, in the actor's frame: where gaze directions are measured from.
Vec3 eyes_at_rest(const CharacterModel& m) {
  return handle_position(m, m.rest_pose(), m.handle("Head.eyes"));
}

// A direction as azimuth (about +Y, the actor's left positive) and elevation, radians.
struct GazeAngles {
  double azimuth = 0.0;
  double elevation = 0.0;
};

GazeAngles angles_of(const Vec3& d) {
  return {std::atan2(d.x, d.z), std::atan2(d.y, std::hypot(d.x, d.z))};
}

Vec3 direction_of(const GazeAngles& a) {
  return {std::sin(a.azimuth) * std::cos(a.elevation), std::sin(a.elevation),
          std::cos(a.azimuth) * std::cos(a.elevation)};
}

Vec3 annotated_target(const BaseMotion& b) {
  const Annotation* a = b.find_annotation("target");
  return {a->values[0], a->values[1], a->values[2]};
}

// Each base motion's gaze direction as a lattice point (azimuth, elevation, 0).
std::vector<Vec3> gaze_points(const PreparedStyle& style) {
  const Vec3 eyes = eyes_at_rest(style.model());
  std::vector<Vec3> out;
  for (const PreparedBaseMotion& b : style.base_motions()) {
    const GazeAngles a = angles_of(annotated_target(*b.source) - eyes);
    out.push_back({a.azimuth, a.elevation, 0.0});
  }
  return out;
}

std::string degrees(double radians) { return format_number(std::round(radians * kRadToDeg)); }

// The target (actor frame) moved onto the nearest direction within the lattice's angles, at the
// same distance from the eyes; the move reported with the style's range.
Vec3 clamp_to_gaze_range(const PreparedStyle& style, const Vec3& local,
                         std::vector<std::string>& reports) {
  const std::vector<Vec3> points = gaze_points(style);
  Vec3 lo(1e9), hi(-1e9);
  for (const Vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const Vec3 eyes = eyes_at_rest(style.model());
  const GazeAngles a = angles_of(local - eyes);
  const GazeAngles c{std::clamp(a.azimuth, lo.x, hi.x), std::clamp(a.elevation, lo.y, hi.y)};
  // (Within a hundredth of a degree is within: the lattice's angles come from rounded points.)
  if (std::abs(c.azimuth - a.azimuth) + std::abs(c.elevation - a.elevation) < kAngleSlack) {
    return local;
  }
  const Vec3 clamped = eyes + glm::length(local - eyes) * direction_of(c);
  reports.push_back("target " + format_number(local.x) + "," + format_number(local.y) + "," +
                    format_number(local.z) + " (azimuth " + degrees(a.azimuth) + ", elevation " +
                    degrees(a.elevation) + " degrees) is beyond the gaze range of style '" +
                    style.name() + "' (azimuth " + degrees(lo.x) + ".." + degrees(hi.x) +
                    ", elevation " + degrees(lo.y) + ".." + degrees(hi.y) +
                    " degrees); clamped to azimuth " + degrees(c.azimuth) + ", elevation " +
                    degrees(c.elevation));
  return clamped;
}

class Peer final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  void validate_model(const ActionInputs& in, std::vector<Finding>& f) const override {
    for (const ParameterSetting& s : in.settings) {
      if (s.name != "target") continue;
      if (std::optional<Finding> missing = missing_target(s, in)) {
        f.push_back(*missing);
        continue;
      }
      const Vec3 local =
          in.start.frame.to_local(*target_world(s.value.target, in, target_time(in)));
      const double d = glm::length(local - eyes_at_rest(*in.model));
      if (d < kMinDistance) {
        f.push_back({"target",
                     "parameter 'target' is " + format_number(std::round(d * 1000.0)) +
                         " mm from the eyes; expected at least " +
                         format_number(kMinDistance * 1000.0) + " mm (a direction to look along)",
                     true});
      }
    }
  }

  ParameterValue model_default(const ParameterDecl& d, const ActionInputs& in) const override {
    const std::vector<PreparedBaseMotion>& bms = in.style->base_motions();
    ParameterValue v;
    if (d.name == "target") {
      // The base motion looking most nearly straight ahead.
      const std::vector<Vec3> points = gaze_points(*in.style);
      size_t best = 0;
      for (size_t i = 1; i < points.size(); ++i) {
        if (glm::length(points[i]) < glm::length(points[best])) best = i;
      }
      v.target.point = annotated_target(*bms[best].source);
    } else if (d.name == "hold-duration") {
      double sum = 0.0;
      for (const PreparedBaseMotion& b : bms) {
        sum += b.source->key_times[kAway].seconds - b.source->key_times[kLook].seconds;
      }
      v.number = sum / double(bms.size());
    }
    return v;
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;
};

MotionModelOutput Peer::run(const ActionInputs& in, std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  const PreparedStyle& style = *in.style;
  MotionModelOutput out;
  const Vec3 requested = in.start.frame.to_local(
      *target_world(bound(params, "target").value.target, in, target_time(in)));
  const Vec3 local = clamp_to_gaze_range(style, requested, out.reports);
  const Vec3 target = in.start.frame.to_world(local);

  const GazeAngles a = angles_of(local - eyes_at_rest(m));
  const std::vector<MotionWeight> weights =
      lattice_weights(gaze_points(style), {a.azimuth, a.elevation, 0.0});
  std::vector<WeightedClip> inputs;
  for (const MotionWeight& w : weights) {
    const PreparedBaseMotion& b = style.base_motions()[w.index];
    inputs.push_back({b.clip, b.source->key_times, w.weight});
  }
  const BaseMotion& dominant = *style.base_motions()[weights.front().index].source;
  std::vector<KeyTime> times = blend_key_times(inputs, in.start.time);
  const double stretch =
      bound(params, "hold-duration").value.number - (times[kAway].seconds - times[kLook].seconds);
  for (size_t k = kAway; k < times.size(); ++k) times[k].seconds += stretch;
  snap_to_frames(times, in.start.time, in.fps);
  const BlendedMotion blended = blend_base_motions(inputs, times);
  StanceFit stance = fit_stance(place_in_frame(blended.clip, in.start.frame), times,
                                foot_phases(dominant), in.start.pose);
  out.reports.insert(out.reports.end(), stance.notes.begin(), stance.notes.end());

  // The gaze corrected at look and away by the torso, neck and head alone: the feet and arms
  // keep the blend's motion.
  const Handle& eyes = m.handle("Head.eyes");
  const ik::ActorPoint eyes_point = ik::actor_point(m, "Head.eyes");
  const GroupSet upper = group_bit(m.group_index("Torso")) | group_bit(m.group_index("Head_Neck"));
  std::vector<GoalKey> keys;
  for (int k : {kLook, kAway}) {
    GoalKey key{times[k].seconds, {}};
    key.constraints.push_back(
        std::make_shared<ik::AimConstraint>(eyes_point, Vec3(0.0, 0.0, 1.0), target, 0));
    keys.push_back(std::move(key));
  }
  const double zeros[] = {times.front().seconds, times.back().seconds};
  const GoalWarp warped = warp_to_goals(stance.motion, keys, zeros, upper);

  out.motion = warped.clip;
  out.key_times = times;
  out.invariants = footstep_invariants(m, *out.motion, times, stance.phases, stance.overrides);
  ActionInvariant gaze;
  gaze.name = "gaze on target";
  gaze.kind = InvariantKind::kAim;
  gaze.handle = {"Head.eyes", eyes.bodypart, eyes.point};
  gaze.point = target;
  gaze.from = kLook;
  gaze.to = kAway;
  gaze.priority = 1;
  out.invariants.push_back(gaze);
  ActionGoal goal;
  goal.name = "gaze";
  goal.kind = GoalKind::kDirection;
  goal.handle = gaze.handle;
  goal.canonical = kLook;
  goal.target = target;
  goal.tolerance = kGazeTolerance;
  out.goals.push_back(goal);
  // As for reach: the look is bracketed, the away keyed by the gaze's deactivation.
  out.brackets = {{double(kLook), m.all_groups()}};
  if (!warped.solved) out.reports.push_back("the IK did not meet the gaze at its key");
  return out;
}

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "peer";
  e.summary = "look at a target with the eyes, head and upper body; hold; look away";
  e.requirements.motion_model = "peer";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  e.requirements.annotations = {{"target", AnnotationShape::kVector}};
  ParameterDecl target = declare("target", ParameterType::kTarget, "m",
                                 "the point looked at (actor frame), ACTOR:HANDLE or body:NAME");
  target.min_point = {-50.0, -1.0, -50.0};
  target.max_point = {50.0, 50.0, 50.0};
  ParameterDecl hold = declare("hold-duration", ParameterType::kDuration, "s",
                               "seconds the eyes stay on the target, from look to away");
  hold.min = 0.0;
  hold.max = 10.0;
  e.parameters = {target, hold};
  e.goals = {
      {"gaze", GoalKind::kDirection, "Head.eyes +Z points at the target", "look", kGazeTolerance}};
  e.achieve_goal = "look";
  e.release_goal = "away";
  e.align_key_time = "start";
  e.factory = [] { return std::unique_ptr<MotionModel>(new Peer()); };
  return e;
}

}  // namespace

MotionModelEntry peer_model() { return make_entry(); }

}  // namespace shaker::motion
