#include "motion/invariant.h"

#include <cmath>

#include "core/error.h"
#include "ik/orientation_constraints.h"
#include "ik/position_constraints.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

std::string where(const ActionInvariant& inv) { return "invariant '" + inv.name + "'"; }

void check_point(const CharacterModel& m, const ActionInvariant& inv, const BodyPoint& p) {
  if (p.bodypart < 0 || p.bodypart >= m.bodypart_count()) {
    throw Error(where(inv) + ": bodypart index " + std::to_string(p.bodypart) +
                " is outside the model's " + std::to_string(m.bodypart_count()) + " bodyparts");
  }
  if (!is_finite(p.point)) throw Error(where(inv) + ": the point is not finite");
}

bool same_point(const BodyPoint& a, const BodyPoint& b) {
  return a.bodypart == b.bodypart && a.point == b.point;
}

ik::ActorPoint actor_point(const BodyPoint& p, int actor) { return {actor, p.bodypart, p.point}; }

ik::ConstraintPtr make_constraint(const ActionInvariant& inv, int actor, const ClipPtr& motion) {
  const ik::ActorPoint at = actor_point(inv.handle, actor);
  switch (inv.kind) {
    case InvariantKind::kNail:
      return std::make_shared<ik::NailConstraint>(at, inv.point, inv.priority);
    case InvariantKind::kOrientation:
      return std::make_shared<ik::OrientationConstraint>(ik::BodyFrame{actor, inv.handle.bodypart},
                                                         inv.orientation, inv.priority);
    case InvariantKind::kAim:
      if (inv.target && motion) {
        const BodyPoint p = *inv.target;
        return std::make_shared<ik::AimConstraint>(
            at, inv.axis,
            [motion, p](double t) {
              Pose pose = motion->model().rest_pose();
              motion->pose(motion->interval().clamp(t), pose);
              return world_point(motion->model(), pose, p.bodypart, p.point);
            },
            inv.priority);
      }
      if (inv.target) {
        return std::make_shared<ik::AimConstraint>(at, inv.axis, actor_point(*inv.target, actor),
                                                   inv.priority);
      }
      return std::make_shared<ik::AimConstraint>(at, inv.axis, inv.point, inv.priority);
    case InvariantKind::kAboveFloor:
      return std::make_shared<ik::HalfPlaneConstraint>(at, Vec3(0.0, 1.0, 0.0), inv.point.y,
                                                       inv.priority);
    case InvariantKind::kTouch:
      return std::make_shared<ik::PointToPointConstraint>(at, actor_point(*inv.target, actor),
                                                          inv.priority);
  }
  return nullptr;
}

}  // namespace

const char* invariant_kind_name(InvariantKind kind) {
  switch (kind) {
    case InvariantKind::kNail:
      return "nail";
    case InvariantKind::kOrientation:
      return "orientation";
    case InvariantKind::kAim:
      return "aim";
    case InvariantKind::kAboveFloor:
      return "above-floor";
    case InvariantKind::kTouch:
      return "touch";
  }
  return "nail";
}

void check_invariants(const CharacterModel& m, std::span<const ActionInvariant> invariants,
                      int key_time_count) {
  const double last = key_time_count - 1;
  for (size_t i = 0; i < invariants.size(); ++i) {
    const ActionInvariant& inv = invariants[i];
    if (!std::isfinite(inv.from) || !std::isfinite(inv.to) || inv.from < 0.0 || inv.to > last ||
        inv.to < inv.from) {
      throw Error(where(inv) + ": expected a canonical-time interval within 0.." +
                  format_number(last) + ", found " + format_number(inv.from) + ".." +
                  format_number(inv.to));
    }
    check_point(m, inv, inv.handle);
    if (inv.target) check_point(m, inv, *inv.target);
    if ((inv.kind == InvariantKind::kTouch) && !inv.target) {
      throw Error(where(inv) + ": a touch invariant needs a target point");
    }
    if (!is_finite(inv.point) || !is_finite(inv.axis) || !is_finite(inv.orientation)) {
      throw Error(where(inv) + ": its value is not finite");
    }
    for (size_t j = 0; j < i; ++j) {
      const ActionInvariant& o = invariants[j];
      if (o.kind == inv.kind && same_point(o.handle, inv.handle) && o.from < inv.to &&
          inv.from < o.to) {
        throw Error(where(inv) + ": overlaps invariant '" + o.name + "' of the same kind on " +
                    "the same point (" + format_number(o.from) + ".." + format_number(o.to) +
                    "); at most one is active at any instant");
      }
    }
  }
}

TimeInterval invariant_seconds(const ActionInvariant& inv, std::span<const KeyTime> key_times) {
  return invariant_seconds(inv, ActionClock{key_times, {}});
}

TimeInterval invariant_seconds(const ActionInvariant& inv, const ActionClock& clock) {
  return {clock.seconds(inv.from), clock.seconds(inv.to)};
}

std::vector<ik::TimedConstraint> to_timed_constraints(const CharacterModel& m,
                                                      std::span<const ActionInvariant> invariants,
                                                      std::span<const KeyTime> key_times, int actor,
                                                      const ClipPtr& motion) {
  return to_timed_constraints(m, invariants, ActionClock{key_times, {}}, actor, motion);
}

std::vector<ik::TimedConstraint> to_timed_constraints(const CharacterModel& m,
                                                      std::span<const ActionInvariant> invariants,
                                                      const ActionClock& clock, int actor,
                                                      const ClipPtr& motion) {
  check_invariants(m, invariants, int(clock.key_times.size()));
  std::vector<ik::TimedConstraint> out;
  out.reserve(invariants.size());
  for (const ActionInvariant& inv : invariants) {
    GroupSet groups = ik::chain_groups(m, inv.handle.bodypart);
    if (inv.kind == InvariantKind::kAim) {
      // A gaze at a point of the body turns the aiming bodypart's own group (the head and neck)
      // and is keyed on the groups that carry its target, so the clean-up's displacement of the
      // arm it watches stays continuous where the gaze switches on and off, and a torso leaning
      // to look does not carry the arm off its path. A gaze at a world point is keyed on its
      // whole chain (neck, torso, root): the per-frame pass turns them all, and unkeyed, their
      // correction would drop in one frame where the gaze ends (a peer segued into a reach).
      if (inv.target) {
        groups = group_bit(m.bodypart(inv.handle.bodypart).group) |
                 ik::chain_groups(m, inv.target->bodypart);
      }
    } else if (inv.target) {
      groups |= ik::chain_groups(m, inv.target->bodypart);
    }
    out.push_back({make_constraint(inv, actor, motion), invariant_seconds(inv, clock), groups});
  }
  return out;
}

BodyPoint mirror_point(const CharacterModel& m, const BodyPoint& p) {
  BodyPoint r = p;
  r.bodypart = m.bodypart(p.bodypart).mirror;
  r.point.x = -p.point.x;
  if (!p.handle.empty()) {
    // Standard handles are named <Bodypart>.<handle>: the counterpart bodypart, same handle.
    const size_t dot = p.handle.find('.');
    const std::string name = m.bodypart(r.bodypart).name + p.handle.substr(dot);
    r.handle = m.find_handle(name) >= 0 ? name : "";
  }
  return r;
}

ActionInvariant mirror_invariant(const CharacterModel& m, const ActionInvariant& inv) {
  ActionInvariant r = inv;
  r.handle = mirror_point(m, inv.handle);
  if (inv.target) r.target = mirror_point(m, *inv.target);
  r.point.x = -inv.point.x;
  r.axis.x = -inv.axis.x;
  // Reflection across X = 0 maps a rotation's quaternion (w, x, y, z) to (w, x, -y, -z).
  r.orientation =
      Quat(inv.orientation.w, inv.orientation.x, -inv.orientation.y, -inv.orientation.z);
  return r;
}

}  // namespace shaker::motion
