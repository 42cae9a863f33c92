#include "ik/example_motions.h"

#include <cmath>
#include <memory>
#include <vector>

#include "clip/keyframed_primitive.h"
#include "core/error.h"
#include "ik/orientation_constraints.h"
#include "ik/position_constraints.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::ik {

namespace {

KeyframedCurves empty_curves(const CharacterModel& h) {
  if (h.bodypart_count() != kHumanoidPartCount)
    throw Error("example motions: expected the canonical humanoid, found '" + h.class_name() + "'");
  KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  return c;
}

Quat about_x(double a) { return axis_angle(Vec3(1, 0, 0), a); }

void key(KeyframedCurves& c, int part, double t, const Quat& q) {
  c.rotations[part].times.push_back(t);
  c.rotations[part].values.push_back(q);
}

}  // namespace

ClipPtr example_reach(const CharacterModel& h) {
  KeyframedCurves c = empty_curves(h);
  // Shoulder flexion with the elbow bent, a slight forward lean: the palm ends in front of the
  // chest, short of full extension so that a target further away is reachable.
  const double times[] = {0.0, kReachStart, kReachGoal, kReachSettle, kReachEnd};
  const double bicep[] = {0.0, 0.0, -1.25, -1.2, -1.2};
  // The relaxed arm hangs a little bent, so the spline's overshoot before the reach stays
  // within the elbow's range.
  const double elbow[] = {-0.15, -0.15, -1.0, -1.05, -1.05};
  const double lean[] = {0.0, 0.0, 0.12, 0.1, 0.1};
  for (int i = 0; i < 5; ++i) {
    key(c, kRBicep, times[i], about_x(bicep[i]));
    key(c, kRForearm, times[i], about_x(elbow[i]));
    key(c, kAbdomen, times[i], about_x(lean[i]));
  }
  return std::make_shared<KeyframedPrimitive>(h, std::move(c));
}

ClipPtr example_sway(const CharacterModel& h, double seconds, double fps) {
  if (!(seconds >= 1.0) || !std::isfinite(seconds) || !(fps >= 2.0) || !std::isfinite(fps))
    throw Error("example sway: expected at least one second at 2 fps or more");
  KeyframedCurves c = empty_curves(h);
  // Keys every half second, the last at the final frame (none closer than 0.1 s before it).
  const double last = seconds - 1.0 / fps;
  std::vector<double> times;
  for (int i = 0; 0.5 * i < last - 0.1; ++i) times.push_back(0.5 * i);
  times.push_back(last);
  for (double t : times) {
    const double p = 0.9 * t;
    key(c, kAbdomen, t, quat_exp(Vec3(0.08 * std::sin(p), 0.15 * std::sin(0.7 * p), 0.0)));
    key(c, kRBicep, t, quat_exp(Vec3(-0.6 - 0.4 * std::sin(1.3 * p), 0.0, -0.2)));
    key(c, kRForearm, t, about_x(-0.8 - 0.3 * std::cos(p)));
    key(c, kLBicep, t, quat_exp(Vec3(-0.5 - 0.4 * std::cos(1.1 * p), 0.0, 0.2)));
    key(c, kLForearm, t, about_x(-0.9 - 0.3 * std::sin(p)));
  }
  return std::make_shared<KeyframedPrimitive>(h, std::move(c));
}

ExampleScene example_planted_scene(const CharacterModel& h, double seconds, double fps) {
  ExampleScene s;
  s.rough_cut = example_sway(h, seconds, fps);
  Transform w[kMaxBodyparts];
  world_transforms(h, h.rest_pose(), std::span<Transform>(w, h.bodypart_count()));
  const TimeInterval all = s.rough_cut->interval();
  for (const char* foot : {"L_Foot", "R_Foot"}) {
    const ActorPoint ball = actor_point(h, std::string(foot) + ".ball");
    const GroupSet g = chain_groups(h, ball.bodypart);
    s.constraints.push_back(
        {std::make_shared<NailConstraint>(ball, w[ball.bodypart].apply(ball.local)), all, g});
    s.constraints.push_back({std::make_shared<OrientationConstraint>(BodyFrame{0, ball.bodypart},
                                                                     w[ball.bodypart].rotation),
                             all, g});
  }
  const ActorPoint palm = actor_point(h, "R_Hand.palm");
  Pose p = h.rest_pose();
  for (int k = 0; k + 1 <= int(seconds); ++k) {
    // Up to 8 cm from where the sway puts the palm half-way through the second.
    s.rough_cut->pose(k + 0.5, p);
    world_transforms(h, p, std::span<Transform>(w, h.bodypart_count()));
    const Vec3 target = w[palm.bodypart].apply(palm.local) +
                        0.08 * Vec3(std::sin(1.7 * k), 0.5 * std::cos(2.3 * k), std::cos(1.1 * k));
    s.constraints.push_back({std::make_shared<NailConstraint>(palm, target, 1),
                             {double(k), std::min(k + 1.0, seconds) - 1.0 / fps},
                             chain_groups(h, palm.bodypart)});
  }
  return s;
}

}  // namespace shaker::ik
