// Retargeting a BVH motion onto a character model (the canonical humanoid): rest-pose
// alignment, scaling by the ratio of leg lengths, joint-map folding, conversion into each target
// joint's native DOFs with clamping to its limits, root translation in metres in our axes, the
// floor put at y = 0, and a synthetic rest frame 0 dropped (io/rest_frame.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "clip/sampled_primitive.h"
#include "io/bvh.h"
#include "io/footsteps.h"
#include "io/joint_map.h"
#include "io/rest_frame.h"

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
  int source_frames = 0;             // frames in the file
  bool dropped_first_frame = false;  // a synthetic rest frame 0 (io/rest_frame.h)
  int dropped_frames = 0;            // it and the frames easing out of it
  double floor_height = 0.0;         // source floor in our metres, subtracted from the root
  // Where the source's heel (ankle joint) and ball (toe joint) rest on the floor, in the frame
  // of Retargeted::source_heel and source_ball: the floors of its footsteps (each foot's points
  // moved so that its floors are these).
  double source_heel_height = 0.0, source_ball_height = 0.0;
  double floor_tilt_degrees = 0.0;  // the capture floor's tilt, levelled
  // Per target bodypart, how far our rest segment is from the source's after the rest alignment
  // (io/rest_alignment.h RestAlignment::residual_degrees; -1 without a source direction).
  std::vector<double> alignment_residual_degrees;
  // Per target bodypart, degrees its rest alignment was turned from the motion
  // (io/leaf_calibration.h; 0 for most).
  std::vector<double> leaf_calibration_degrees;
  std::vector<ClampStats> clamping;  // per target bodypart
  int clamped_joint_frames = 0;      // sum over bodyparts
  double max_clamp_degrees = 0.0;
  std::vector<std::string> warnings;
};

struct Retargeted {
  SampledFrames frames;  // at the source frame rate, every group defined
  // The source's own foot points (ankle as heel, toe joint as ball), metres in our axes with
  // its floor levelled and moved like the root and each foot onto the floor, per frame, [0] left
  // and [1] right: where the source's feet were planted.
  std::array<std::vector<Vec3>, 2> source_heel, source_ball;
  // The source's plants (io/footsteps.h detect_footsteps of source_heel and source_ball on
  // their floors), at the source frame rate; while a foot is planted our foot stands on the
  // floor (its sole within kPlantedSole of it).
  std::vector<FootPlant> source_plants;
  // Per frame, bit b set when the limits moved bodypart b (kMaxBodyparts <= 64).
  std::vector<uint64_t> clamped;
  RetargetReport report;
};

// The smallest rotation taking unit vector u to unit vector v.
Quat rotation_between(const Vec3& u, const Vec3& v);

// Requires the target's two legs (io/legs.h) and the map bound to `target`.
Retargeted retarget(const BvhMotion& motion, const BoundJointMap& map, const CharacterModel& target,
                    const RetargetOptions& options = {});

}  // namespace shaker
