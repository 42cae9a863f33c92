// The source side of a retargeting: the BVH joints each foot stands on, the joints a retargeting
// needs, and the source's pose frame by frame in our metres and axes (its floor levelled and
// lifted to ours once the floor is known).
#pragma once

#include <array>
#include <vector>

#include "io/bvh.h"
#include "io/joint_map.h"
#include "io/legs.h"

namespace shaker {

// Per foot ([0] left, [1] right): the source joint at the heel (the ankle) and at the ball (the
// toe joint, or without one the foot's first descendant away from the ankle, or the ankle).
struct SourceFeet {
  std::array<int, 2> heel{}, ball{};
};
SourceFeet source_feet(const BvhMotion& motion, const BoundJointMap& map,
                       const std::array<Leg, 2>& legs, const std::vector<Vec3>& rest);

// The joints `ends` and all their ancestors, in file order (parents first).
std::vector<int> joints_and_ancestors(const BvhMotion& motion, const std::vector<int>& ends);

// Frame f of the motion (counted from `first`, the first frame kept) as world rotations and
// positions of its joints, scaled to metres, levelled by `level` and raised by `lift`.
class SourcePoser {
 public:
  SourcePoser(const BvhMotion& motion, int first, double scale);

  // Keep the local rotations of `joints` for `frames` frames on their first pose (so a second
  // pass over them does not convert the channels again).
  void keep(const std::vector<int>& joints, int frames);
  // Poses `joints` (parents before children) at frame f; `first_pass` stores the kept ones.
  void pose(int f, const std::vector<int>& joints, bool first_pass);

  const BvhMotion& motion() const { return motion_; }

  Quat level = identity_quat();
  Vec3 lift{0.0};
  std::vector<Quat> global;
  std::vector<Vec3> position;

 private:
  const BvhMotion& motion_;
  int first_ = 0;
  double scale_ = 1.0;
  std::vector<Quat> kept_;  // frame-major, slot_[j] is joint j's place in a frame, or -1
  std::vector<int> slot_;
  int slots_ = 0;
};

}  // namespace shaker
