// jump (thesis 5.1.4, 5.3, appendix B's jump-both-feet): a standing jump on both feet to a
// landing place and facing — forward, sideways, back, in place, up onto or down off a platform —
// rising a given clearance above the higher of its take-off and landing heights. Each style's
// base motions are a jump in place and one straight ahead (annotation `distance`); the forward
// part of the landing weighs them (linear, clamped to the style's range) and everything else is
// the deformation: the blend is carried onto the landing place and facing, its flight retimed to
// the time the ballistic arc of the asked clearance takes (on whole frames), its centre of mass
// put on that arc (motion/jump_flight.h). Feet are planted until take-off, where they really
// stand, and from landing, on the landing place at its height.
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "motion/base_motion_blend.h"
#include "motion/base_motion_weights.h"
#include "motion/gesture.h"
#include "motion/jump_flight.h"
#include "motion/models/models.h"
#include "motion/stance.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/shape.h"

namespace shaker::motion {

namespace {

constexpr const char* kKeyTimes[] = {"start", "crouch", "takeoff", "land", "absorb", "end"};
constexpr int kCrouch = 1, kTakeoff = 2, kLand = 3, kAbsorb = 4;
constexpr double kLandingTolerance = 0.02;            // m, each ball on its landing place
constexpr double kFacingTolerance = 2.0 * kDegToRad;  // the landing feet's heading
constexpr double kMaxReach = 1.6;                     // m, the farthest landing on the floor plane

MotionModelEntry make_entry();

double distance_of(const BaseMotion& b) { return b.find_annotation("distance")->values[0]; }

// The take-off surface's height: where the feet really stand (their balls above the rest height).
double surface_height(const CharacterModel& m, const Pose& pose) {
  double sum = 0.0;
  const std::vector<FootPlacement> feet = measure_stance(m, pose);
  for (const FootPlacement& f : feet) {
    const Handle& ball = m.handle(ball_handle(m, f.foot));
    sum += f.ball.y - handle_position(m, m.rest_pose(), ball).y;
  }
  return feet.empty() ? 0.0 : sum / double(feet.size());
}

// The centre of mass's highest point above the higher of its heights at take-off and landing,
// over a base motion's own flight (the clearance it was performed with).
double own_clearance(const PreparedBaseMotion& b) {
  const CharacterModel& m = b.clip->model();
  const double t0 = b.source->key_times[kTakeoff].seconds, t1 = b.source->key_times[kLand].seconds;
  Pose p;
  b.clip->pose(t0, p);
  const double y0 = centre_of_mass(m, p).y;
  b.clip->pose(t1, p);
  const double y1 = centre_of_mass(m, p).y;
  return apex_of_flight(y0, y1, t1 - t0) - std::max(y0, y1);
}

class Jump final : public MotionModel {
 public:
  const MotionModelEntry& entry() const override {
    static const MotionModelEntry e = make_entry();
    return e;
  }

 protected:
  ParameterValue model_default(const ParameterDecl& d, const ActionInputs& in) const override {
    ParameterValue v;
    if (d.name == "landing") {
      v.vector = {0.0, 0.0, distance_of(*in.style->base_motions().back().source)};
    } else if (d.name == "height") {
      double sum = 0.0;
      for (const PreparedBaseMotion& b : in.style->base_motions()) sum += own_clearance(b);
      // (kept within the legal range, should a style's own flights be lower or higher)
      v.number = std::clamp(sum / double(in.style->base_motions().size()), d.min, d.max);
    }
    return v;  // turn: 0
  }

  void validate_model(const ActionInputs& in, std::vector<Finding>& f) const override {
    for (const ParameterSetting& s : in.settings) {
      if (s.name != "landing") continue;
      const double reach = std::hypot(s.value.vector.x, s.value.vector.z);
      if (reach > kMaxReach + 1e-9) {
        f.push_back({"landing",
                     "parameter 'landing' = " + format_number(s.value.vector.x) + "," +
                         format_number(s.value.vector.y) + "," + format_number(s.value.vector.z) +
                         " is " + format_number(reach) + " m away on the floor; expected at most " +
                         format_number(kMaxReach) + " m (a standing jump)",
                     true});
      }
    }
  }

  MotionModelOutput run(const ActionInputs& in, std::vector<BoundParameter> params) const override;
};

// The base motions weighed by the landing's forward part, blended and snapped to frames.
BlendedMotion blend_for(const PreparedStyle& style, double forward, double start, double fps,
                        const BaseMotion*& dominant) {
  std::vector<Vec3> points;
  for (const PreparedBaseMotion& b : style.base_motions())
    points.push_back({distance_of(*b.source), 0.0, 0.0});
  const std::vector<MotionWeight> weights = lattice_weights(points, {forward, 0.0, 0.0});
  std::vector<WeightedClip> inputs;
  for (const MotionWeight& w : weights) {
    const PreparedBaseMotion& b = style.base_motions()[w.index];
    inputs.push_back({b.clip, b.source->key_times, w.weight});
  }
  dominant = style.base_motions()[weights.front().index].source;
  std::vector<KeyTime> times = blend_key_times(inputs, start);
  snap_to_frames(times, start, fps);
  return blend_base_motions(inputs, times);
}

// Where each heel and ball lands: where the style's own landing (the blend at `land`, in the
// frame of its end pose) puts it in the asked landing frame, on the landing surface. For keyed
// styles that is the rest stance; a captured one lands with the performer's stance.
struct LandingPlace {
  std::string handle;
  Vec3 at{0.0};  // world
  double heading = 0.0;
};

std::vector<LandingPlace> landing_places(const CharacterModel& m, const Pose& base_land,
                                         const ActorFrame& base_end, const ActorFrame& to) {
  std::vector<LandingPlace> out;
  for (const FootPlacement& f : measure_stance(m, base_land)) {
    const double heading = to.facing + f.heading - base_end.facing;
    for (const std::string& name : {heel_handle(m, f.foot), ball_handle(m, f.foot)}) {
      const Vec3 rest = handle_position(m, m.rest_pose(), m.handle(name));
      Vec3 at = to.to_world(glm::inverse(base_end.rotation()) *
                            ((name == heel_handle(m, f.foot) ? f.heel : f.ball) - base_end.origin));
      at.y = to.origin.y + rest.y;
      out.push_back({name, at, heading});
    }
  }
  return out;
}

const LandingPlace& place_of(std::span<const LandingPlace> places, const std::string& handle) {
  for (const LandingPlace& p : places) {
    if (p.handle == handle) return p;
  }
  throw Error("jump: no landing place for '" + handle + "'");
}

// The plant nails raised onto the surfaces they stand on (footstep_invariants puts them on the
// floor): before take-off the take-off surface; from landing exactly the landing places.
void raise_plants(const CharacterModel& m, std::vector<ActionInvariant>& invariants,
                  const ActorFrame& from, std::span<const LandingPlace> places) {
  for (ActionInvariant& inv : invariants) {
    if (!inv.plant) continue;
    if (inv.from >= kLand) {
      inv.point = place_of(places, inv.handle.handle).at;
    } else {
      inv.point.y =
          handle_position(m, m.rest_pose(), m.handle(inv.handle.handle)).y + from.origin.y;
    }
  }
}

// Over the flight the soles and toe tips stay above the lower of the two surfaces: the legs of a
// low jump swing down for the landing while the body is still near the floor. (The final cut's
// IK lifts a foot a few centimetres at most, which moves the centre of mass by millimetres.)
void clear_the_floor(const CharacterModel& m, std::vector<ActionInvariant>& out, double floor) {
  for (const FootPlacement& f : measure_stance(m, m.rest_pose())) {
    const int toes = toes_of(m, f.foot);
    const Shape& foot = m.bodypart(f.foot).shape;
    const Shape& tip = m.bodypart(toes).shape;
    const BodyPoint points[] = {
        {"", f.foot, foot.centre + 0.5 * Vec3(0.0, -foot.extent.y, -foot.extent.z)},
        {"", f.foot, foot.centre + 0.5 * Vec3(0.0, -foot.extent.y, foot.extent.z)},
        {"", toes, tip.centre + 0.5 * Vec3(0.0, -tip.extent.y, tip.extent.z)}};
    for (const BodyPoint& p : points) {
      ActionInvariant inv;
      inv.name = m.bodypart(p.bodypart).name + " clear of the floor";
      inv.kind = InvariantKind::kAboveFloor;
      inv.handle = p;
      inv.point = {0.0, floor, 0.0};
      inv.from = kTakeoff;
      inv.to = kLand;
      out.push_back(inv);
    }
  }
}

std::vector<ActionGoal> landing_goals(const CharacterModel& m,
                                      std::span<const LandingPlace> places) {
  std::vector<ActionGoal> goals;
  for (const char* name : {"L_Foot.ball", "R_Foot.ball"}) {
    const Handle& h = m.handle(name);
    ActionGoal g;
    g.name = std::string(name) + " landed";
    g.handle = {name, h.bodypart, h.point};
    g.canonical = kLand;
    g.target = place_of(places, name).at;
    g.tolerance = kLandingTolerance;
    goals.push_back(g);
  }
  // The facing: the left foot's heel-to-ball line (its Foot frame's +Z) along its landing
  // heading (the new facing, turned as the style turns the foot).
  const Handle& heel = m.handle("L_Foot.heel");
  const LandingPlace& at = place_of(places, "L_Foot.heel");
  ActionGoal facing;
  facing.name = "facing";
  facing.kind = GoalKind::kDirection;
  facing.handle = {"L_Foot.heel", heel.bodypart, heel.point};
  facing.canonical = kLand;
  facing.target = at.at + 10.0 * Vec3(std::sin(at.heading), 0.0, std::cos(at.heading));
  facing.tolerance = kFacingTolerance;
  goals.push_back(facing);
  return goals;
}

MotionModelOutput Jump::run(const ActionInputs& in, std::vector<BoundParameter> params) const {
  const CharacterModel& m = *in.model;
  const Vec3 landing = bound(params, "landing").value.vector;
  const double turn = bound(params, "turn").value.number * kDegToRad;
  const double clearance = bound(params, "height").value.number;
  const BaseMotion* dominant = nullptr;
  const BlendedMotion blended = blend_for(*in.style, landing.z, in.start.time, in.fps, dominant);

  FlightPlan plan;
  plan.fps = in.fps;
  plan.from = {{in.start.frame.origin.x, surface_height(m, in.start.pose), in.start.frame.origin.z},
               in.start.frame.facing};
  plan.to = {landing, turn};
  Pose p;
  blended.clip->pose(blended.key_times.back().seconds, p);
  plan.base_landing = frame_of_pose(p);
  // The flight lasts the whole number of frames nearest the arc's time.
  blended.clip->pose(blended.key_times[kTakeoff].seconds, p);
  const double y0 = centre_of_mass(m, p).y;
  blended.clip->pose(blended.key_times[kLand].seconds, p);
  const double y1 = centre_of_mass(m, p).y + landing.y;
  const double seconds = flight_seconds(y0, y1, std::max(y0, y1) + clearance);
  const double flight = std::max(2.0, std::round(seconds * in.fps)) / in.fps;
  std::vector<KeyTime> times = blended.key_times;
  const double shift = times[kTakeoff].seconds + flight - times[kLand].seconds;
  for (size_t k = kLand; k < times.size(); ++k) times[k].seconds += shift;
  plan.crouch = times[kCrouch].seconds;
  plan.takeoff = times[kTakeoff].seconds;
  plan.landing = times[kLand].seconds;
  plan.absorb = times[kAbsorb].seconds;
  const ClipPtr retimed = retime(blended.clip, blended.key_times, times);
  const ClipPtr jumped = ballistic_jump(retimed, plan);

  const StanceFit stance = fit_stance(jumped, times, foot_phases(*dominant), in.start.pose);
  MotionModelOutput out;
  out.reports = stance.notes;
  out.motion = stance.motion;
  out.key_times = times;
  const ActorFrame to{plan.from.to_world(landing), plan.from.facing + turn};
  out.invariants = footstep_invariants(m, *out.motion, times, stance.phases, stance.overrides);
  blended.clip->pose(blended.key_times[kLand].seconds, p);
  const std::vector<LandingPlace> places = landing_places(m, p, plan.base_landing, to);
  raise_plants(m, out.invariants, plan.from, places);
  clear_the_floor(m, out.invariants, std::min(plan.from.origin.y, to.origin.y));
  out.goals = landing_goals(m, places);
  out.brackets = {{double(kLand), m.all_groups()}};
  return out;
}

MotionModelEntry make_entry() {
  MotionModelEntry e;
  e.name = "jump";
  e.summary = "a standing jump on both feet to a landing place and facing, so high";
  e.requirements.motion_model = "jump";
  e.requirements.key_times.assign(std::begin(kKeyTimes), std::end(kKeyTimes));
  e.requirements.annotations = {{"distance", AnnotationShape::kScalar}};
  ParameterDecl landing = declare(
      "landing", ParameterType::kPosition, "m",
      "where the feet land, in the actor's frame (x left, z forward; y the landing surface's "
      "height above the take-off one: + onto a platform, - down off it), at most 1.6 m away");
  landing.min_point = {-0.8, -0.5, -0.6};
  landing.max_point = {0.8, 0.5, 1.6};
  landing.policy = RangePolicy::kRefuse;
  ParameterDecl turn = declare("turn", ParameterType::kScalar, "deg",
                               "how far the actor turns in the air, + to its left");
  turn.min = -90.0;
  turn.max = 90.0;
  ParameterDecl height = declare(
      "height", ParameterType::kScalar, "m",
      "clearance: how far the centre of mass rises above the higher of its take-off and landing "
      "heights");
  height.min = 0.15;
  height.max = 0.6;
  height.policy = RangePolicy::kRefuse;
  e.parameters = {landing, turn, height};
  e.goals = {{"L_Foot.ball landed", GoalKind::kPosition, "the left ball on its landing place",
              "land", kLandingTolerance},
             {"R_Foot.ball landed", GoalKind::kPosition, "the right ball on its landing place",
              "land", kLandingTolerance},
             {"facing", GoalKind::kDirection,
              "the left foot's heel-to-ball line along the new facing", "land", kFacingTolerance}};
  e.achieve_goal = "crouch";
  e.release_goal = "end";
  e.align_key_time = "start";
  e.factory = [] { return std::unique_ptr<MotionModel>(new Jump()); };
  return e;
}

}  // namespace

MotionModelEntry jump_model() { return make_entry(); }

}  // namespace shaker::motion
