// Retargeting a BVH motion onto a character model (the canonical humanoid): rest-pose
// alignment, scaling by the ratio of leg lengths, joint-map folding, conversion into each target
// joint's native DOFs with clamping to its limits, root translation in metres in our axes, the
// floor put at y = 0, and the cgspeed conversion's synthetic T-pose first frame dropped.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "clip/sampled_primitive.h"
#include "io/bvh.h"
#include "io/joint_map.h"

namespace shaker {

struct RetargetOptions {
  double source_fps = 0.0;  // > 0 overrides the header's Frame Time
  // Level a tilted capture floor and raise or lower the source so its ankles and toes stand as
  // high above the floor (y = 0) as ours. Off for our own BVH files, whose floor is y = 0 by
  // construction (so a round trip changes nothing).
  bool level_floor = true;
};

// How much one bodypart had to be clamped to its joint limits.
struct ClampStats {
  int frames = 0;          // frames in which the limits moved the rotation
  double max_degrees = 0;  // the largest such move
};

struct RetargetReport {
  std::string map_name;
  double metres_per_unit = 0.0;  // the leg-length scale
  double source_fps = 0.0;
  int source_frames = 0;  // frames in the file
  bool dropped_first_frame = false;
  double floor_height = 0.0;  // source floor in our metres, subtracted from the root
  // Where the source's heel (ankle joint) and ball (toe joint) rest on the floor, in the frame
  // of Retargeted::source_heel and source_ball: the floors of its footsteps.
  double source_heel_height = 0.0, source_ball_height = 0.0;
  double floor_tilt_degrees = 0.0;   // the capture floor's tilt, levelled
  std::vector<ClampStats> clamping;  // per target bodypart
  int clamped_joint_frames = 0;      // sum over bodyparts
  double max_clamp_degrees = 0.0;
  std::vector<std::string> warnings;
};

struct Retargeted {
  SampledFrames frames;  // at the source frame rate, every group defined
  // The source's own foot points (ankle as heel, toe joint as ball), metres in our axes with
  // its floor levelled and moved like the root, per frame, [0] left and [1] right: where the
  // source's feet were planted.
  std::array<std::vector<Vec3>, 2> source_heel, source_ball;
  // Per frame, bit b set when the limits moved bodypart b (kMaxBodyparts <= 64).
  std::vector<uint64_t> clamped;
  RetargetReport report;
};

// The smallest rotation taking unit vector u to unit vector v.
Quat rotation_between(const Vec3& u, const Vec3& v);

// True when frame 0 is the synthetic T-pose the cgspeed converter adds: whole-degree rotations,
// a zero root rotation and the root exactly where frame 1 has it.
bool has_synthetic_first_frame(const BvhMotion& motion);

// Requires the target's two legs (io/legs.h) and the map bound to `target`.
Retargeted retarget(const BvhMotion& motion, const BoundJointMap& map, const CharacterModel& target,
                    const RetargetOptions& options = {});

}  // namespace shaker
