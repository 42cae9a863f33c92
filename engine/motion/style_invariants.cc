#include "motion/style_invariants.h"

#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

ActionInvariant convert(const CharacterModel& m, const Invariant& s, const Clip& motion,
                        std::span<const KeyTime> key_times) {
  ActionInvariant inv;
  inv.name = s.name;
  inv.handle = s.handle;
  inv.from = s.from;
  inv.to = s.to;
  inv.priority = 1;
  inv.axis = s.axis;
  Pose p;
  motion.pose(canonical_to_seconds(key_times, s.from), p);
  switch (s.kind) {
    case shaker::InvariantKind::kPosition:
      inv.kind = s.target ? InvariantKind::kTouch : InvariantKind::kNail;
      inv.target = s.target;
      inv.point = world_point(m, p, s.handle.bodypart, s.handle.point);
      break;
    case shaker::InvariantKind::kOrientation: {
      inv.kind = InvariantKind::kOrientation;
      std::vector<Transform> world(size_t(m.bodypart_count()));
      world_transforms(m, p, world);
      inv.orientation = world[s.handle.bodypart].rotation;
      break;
    }
    case shaker::InvariantKind::kAim:
      inv.kind = InvariantKind::kAim;
      inv.target = s.target;
      break;
  }
  return inv;
}

}  // namespace

std::vector<ActionInvariant> style_invariants(const CharacterModel& m, const Style& style,
                                              const Clip& motion,
                                              std::span<const KeyTime> key_times, bool mirrored) {
  std::vector<ActionInvariant> out;
  for (const Invariant& s : style.invariants) {
    Invariant src = s;
    if (mirrored) {
      src.handle = mirror_point(m, s.handle);
      if (s.target) src.target = mirror_point(m, *s.target);
      src.axis.x = -s.axis.x;
    }
    out.push_back(convert(m, src, motion, key_times));
  }
  return out;
}

}  // namespace shaker::motion
