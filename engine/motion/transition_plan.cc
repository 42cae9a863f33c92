#include "motion/transition_plan.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "ik/pose_distance.h"

namespace shaker::motion {

namespace {

double group_mass(const CharacterModel& m, int g) {
  double kg = 0.0;
  for (int p = 0; p < m.bodypart_count(); ++p) {
    if (m.bodypart(p).group == g) kg += m.bodypart(p).mass;
  }
  return kg;
}

void check_inputs(const DurationInputs& in) {
  if (!in.model) throw Error("transition duration: no character model");
  if (!(in.fps > 0.0) || !std::isfinite(in.fps))
    throw Error("transition duration: the frame rate must be positive");
  if (!(in.proto_seconds > 0.0) || !std::isfinite(in.proto_seconds))
    throw Error("transition duration: the prototype transition must last longer than zero");
  if (int(in.limits.size()) < in.model->group_count())
    throw Error("transition duration: mass-speed limits for " + std::to_string(in.limits.size()) +
                " groups, the model has " + std::to_string(in.model->group_count()));
}

// The group's own duration under the method; `fast` is its fast-as-possible one.
double group_seconds(TransitionDuration method, const GroupTiming& t, double fast,
                     double proto_seconds, double still) {
  switch (method) {
    case TransitionDuration::kConstant:
      return proto_seconds;
    case TransitionDuration::kFastAsPossible:
      return fast;
    case TransitionDuration::kProportional:
    case TransitionDuration::kUnspecified:
      break;
  }
  if (t.proto_distance < still) return fast / kNormalSpeedFraction;  // R_pd
  return proto_seconds * t.distance / t.proto_distance;
}

}  // namespace

TransitionMethods choose_methods(const MotionModelEntry& entry, const TransitionPreferences& style,
                                 const TransitionControls& script) {
  TransitionMethods m;
  m.duration = script.duration.value_or(style.duration != TransitionDuration::kUnspecified
                                            ? style.duration
                                            : entry.transition_duration);
  m.resolve = script.resolve.value_or(
      style.resolve != TransitionResolve::kUnspecified ? style.resolve : entry.transition_resolve);
  if (script.geometry) {
    m.geometry = *script.geometry;
    m.warp_groups = script.warp_groups;
  } else if (style.geometry != TransitionGeometry::kUnspecified) {
    m.geometry = style.geometry;
    m.warp_groups = style.warp_groups;
  } else {
    m.geometry = entry.transition_geometry;
  }
  m.seconds = script.seconds;
  return m;
}

double fastest_legal_seconds(std::span<const GroupTiming> groups, const DurationInputs& in) {
  double s = 0.0;
  for (size_t i = 0; i < groups.size(); ++i) {
    const int g = in.model->group_index(groups[i].group);
    s = std::max(s, kHermitePeak * groups[i].distance / in.limits[g]);
  }
  return s;
}

TransitionTiming transition_duration(const DurationInputs& in, const TransitionMethods& methods) {
  check_inputs(in);
  const CharacterModel& m = *in.model;
  std::vector<double> distance(m.group_count()), proto(m.group_count());
  ik::group_pose_distances(m, in.start, in.end, distance);
  ik::group_pose_distances(m, in.proto_start, in.end, proto);
  TransitionTiming out;
  double sum = 0.0, shortest = INFINITY;
  int moving = 0;
  for (int g = 0; g < m.group_count(); ++g) {
    if (!has_group(in.groups, g)) continue;
    GroupTiming t{m.group_name(g), distance[g], proto[g]};
    const double still = kStillFraction * group_mass(m, g);
    const double fast = kHermitePeak * t.distance / in.limits[g];
    t.seconds = group_seconds(methods.duration, t, fast, in.proto_seconds, still);
    t.moves = t.distance >= still || t.proto_distance >= still;
    if (t.moves) {
      sum += t.seconds;
      shortest = std::min(shortest, t.seconds);
      ++moving;
    }
    out.groups.push_back(std::move(t));
  }
  if (methods.seconds) {
    out.unrounded = *methods.seconds;
  } else if (moving == 0) {
    out.unrounded = methods.duration == TransitionDuration::kConstant ? in.proto_seconds : 0.0;
  } else if (methods.resolve == TransitionResolve::kFastestLegal) {
    out.unrounded = std::max(shortest, fastest_legal_seconds(out.groups, in));
  } else {
    out.unrounded = sum / moving;
  }
  const bool paced = !methods.seconds && methods.duration != TransitionDuration::kFastAsPossible;
  const double fewest =
      std::max(double(kMinTransitionFrames), paced ? std::ceil(kMinPacedTransition * in.fps) : 0.0);
  const double frames = std::max(fewest, std::ceil(out.unrounded * in.fps - 1e-9));
  out.seconds = frames / in.fps;
  return out;
}

namespace {

std::array<TransitionShape, kMaxGroups> method_shapes(const CharacterModel& m,
                                                      const TransitionMethods& methods,
                                                      const Pose& start, const Pose& proto_start) {
  std::array<TransitionShape, kMaxGroups> shapes{};
  const auto all = [&](TransitionShape s) { shapes.fill(s); };
  switch (methods.geometry) {
    case TransitionGeometry::kBlend:
      all(TransitionShape::kBlend);
      return shapes;
    case TransitionGeometry::kWarp:
      all(TransitionShape::kWarp);
      return shapes;
    case TransitionGeometry::kPoseToPose:
      all(TransitionShape::kPoseToPose);
      return shapes;
    case TransitionGeometry::kWarpNamed:
      all(TransitionShape::kPoseToPose);
      for (const std::string& name : methods.warp_groups) {
        const int g = m.find_group(name);
        if (g < 0)
          throw Error("warp-named: no bodypart-group '" + name + "'" +
                      did_you_mean(name, m.group_names()));
        shapes[g] = TransitionShape::kWarp;
      }
      return shapes;
    case TransitionGeometry::kBest:
    case TransitionGeometry::kUnspecified:
      break;
  }
  std::vector<double> deformation(m.group_count());
  ik::group_pose_distances(m, start, proto_start, deformation);
  for (int g = 0; g < m.group_count(); ++g) {
    shapes[g] = deformation[g] < kWarpFraction * group_mass(m, g) ? TransitionShape::kWarp
                                                                  : TransitionShape::kPoseToPose;
  }
  return shapes;
}

}  // namespace

std::array<TransitionShape, kMaxGroups> transition_shapes(const CharacterModel& m,
                                                          const TransitionMethods& methods,
                                                          const Pose& start,
                                                          const Pose& proto_start) {
  std::array<TransitionShape, kMaxGroups> shapes = method_shapes(m, methods, start, proto_start);
  shapes[root_group(m)] = TransitionShape::kWarp;  // the root carries the feet
  for (const Handle& h : m.handles()) {
    const size_t dot = h.name.rfind('.');
    if (dot != std::string::npos && h.name.substr(dot) == ".heel")
      shapes[m.bodypart(h.bodypart).group] = TransitionShape::kWarp;
  }
  return shapes;
}

}  // namespace shaker::motion
