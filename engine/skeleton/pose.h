// A pose (thesis 4.2.1): the root translation plus one unit quaternion per bodypart, each the
// bodypart's rotation relative to its parent (the root's relative to the world). Fixed capacity,
// so clip evaluation and IK never allocate.
#pragma once

#include <array>
#include <cstdint>

#include "core/math.h"

namespace shaker {

inline constexpr int kMaxBodyparts = 64;
inline constexpr int kMaxGroups = 32;

// A set of bodypart-groups, bit g for group g.
using GroupSet = uint32_t;
inline constexpr GroupSet kNoGroups = 0;
inline constexpr GroupSet group_bit(int g) { return GroupSet(1) << g; }
inline constexpr bool has_group(GroupSet s, int g) { return (s >> g) & 1u; }

struct Pose {
  Vec3 root{0.0};
  std::array<Quat, kMaxBodyparts> rotations;

  Pose() { rotations.fill(Quat(1.0, 0.0, 0.0, 0.0)); }
};

// Per-group layer levels for reading a clip-composite below a given layer (thesis A.1,
// "belowLevs"); a level of -1 means "no limit".
struct BelowLevels {
  std::array<int, kMaxGroups> level;
  BelowLevels() { level.fill(-1); }
};

}  // namespace shaker
