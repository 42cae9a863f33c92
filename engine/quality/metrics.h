// Motion-quality metrics over a sampled final-cut (issue 9; the concerns of thesis chapter 8,
// measured): foot skate, floating plants, penetration of the floor, joint-limit violations, goal
// error, continuity (pops) and the centre of mass leaving the support polygon. Every command
// reports them through this module under the keys of docs/metrics.md, which defines each one.
// Data in, data out, stateless; every input is validated before any measuring.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "clip/clip.h"
#include "skeleton/character_model.h"

namespace shaker::quality {

// A sampled motion: pose i at time start + i / fps (metres, seconds). The poses give the root
// translation and one unit quaternion per bodypart of the model (pose.h).
struct MotionFrames {
  const CharacterModel* model = nullptr;
  double fps = 30.0;
  double start = 0.0;
  std::vector<Pose> poses;
};

// floor(duration * fps) + 1 frames over clip.interval(), frame 0 at its start (the constraint
// engine's frames). Throws shaker::Error for a frame rate that is not positive and finite, an
// interval that is not finite or ends before it starts, more than kMaxSampledFrames frames, or a
// clip that lacks a group of its model at a frame.
inline constexpr int kMaxSampledFrames = 216000;  // two hours at 30 fps, ~450 MB of poses
MotionFrames sample_clip(const Clip& clip, double fps);

// A handle planted on the floor over frames [first_frame, last_frame] inclusive: an active foot
// invariant, or a contact io/footsteps detected. The standard names are "L_Foot.heel",
// "L_Foot.ball", "R_Foot.heel", "R_Foot.ball"; any handle of the model may be planted. Plants of
// one handle must not overlap (at most one invariant of a kind on a handle at any instant).
struct Plant {
  std::string handle;
  int first_frame = 0;
  int last_frame = 0;
  // The height above the floor of the surface the handle stands on (a platform a jump lands
  // on), metres: float_mm is measured from it, and penetration_mm also counts the planted
  // bodypart's solid below it. 0: the floor.
  double surface = 0.0;
};

enum class GoalKind { kPosition, kDirection };

// A goal at time `time`, checked at the frame nearest it (as the constraint engine places an
// instantaneous constraint). kPosition: the handle at `target` (world, m), tolerance in metres.
// kDirection: the handle's bodypart axis `axis` (bodypart frame, any length but zero) pointing
// from the handle at `target` (a world point), tolerance in radians.
struct Goal {
  std::string name;
  GoalKind kind = GoalKind::kPosition;
  std::string handle;
  double time = 0.0;
  Vec3 target{0.0};
  Vec3 axis{0.0, 0.0, 1.0};
  double tolerance = 0.0;
};

struct GoalResult {
  std::string name;
  GoalKind kind = GoalKind::kPosition;
  std::string handle;
  int frame = 0;           // the frame the goal was checked at
  double error = 0.0;      // mm (kPosition) or degrees (kDirection)
  double tolerance = 0.0;  // in the same unit as error
  bool met = false;        // error <= tolerance
};

// One handle's pop ratio (Metrics::pop_ratio is the largest over the handles) and the frame its
// worst step arrives at (0 for a handle with no measured step).
struct HandlePop {
  std::string handle;
  double pop_ratio = 0.0;
  int frame = 0;
};

// The keys of docs/metrics.md, in its order. Lengths are mm, angles degrees.
struct Metrics {
  int frames = 0;
  std::optional<double> goal_error_mm;   // the largest over the kPosition goals; none without
  std::optional<double> goal_error_deg;  // the largest over the kDirection goals; none without
  double skate_mm = 0.0;                 // mean horizontal travel per planted frame
  double skate_p95_mm = 0.0;             // its 95th percentile (nearest rank)
  double penetration_mm = 0.0;           // deepest point of any bodypart's solid below the floor
  double float_mm = 0.0;                 // highest a planted handle rises above its rest height
  int limit_violations = 0;              // bodypart-frames outside their joint's limits
  double pop_ratio = 0.0;                // largest step over the steps around it (1 = smooth)
  int com_outside_frames = 0;            // both feet planted, CoM outside the support polygon
  double jerk_p95 = 0.0;                 // m/s^3, every handle's third derivative at 30 fps
  std::vector<GoalResult> goals;         // in the order given
  HandlePop pop;                         // where pop_ratio is (for reports; not a key)
};

struct MetricOptions {
  double floor_height = 0.0;  // world y of the floor, metres
};

// Constants of the definitions (docs/metrics.md): not options, so every command's numbers mean
// the same.
inline constexpr double kLimitTolerance = 1e-6;   // rad a joint may lie beyond its limits
inline constexpr double kPopFloorStep = 0.001;    // m, the smallest step a pop is measured against
inline constexpr double kSupportMargin = 1e-9;    // m, the CoM on the polygon's edge is inside
inline constexpr double kMinGoalDistance = 1e-9;  // m, a direction goal's target from its handle
inline constexpr double kJerkFps = 30.0;          // the rate jerk is differenced at, any motion

// Throws shaker::Error, before measuring anything, for a null model, a frame rate that is not
// positive and finite, a start or floor height that is not finite, a pose with a non-finite root
// or a rotation that is not a finite unit quaternion (|q| within 1e-6 of 1), a plant or goal
// naming a handle the model lacks (with the closest valid name), a plant outside the frames,
// with first_frame > last_frame or overlapping another plant of its handle, a goal without a
// name or with the name of another, a goal whose nearest frame is outside the motion, a goal
// with non-finite values, a direction goal with a zero axis, and a negative tolerance; while
// measuring, for a direction goal whose target is within kMinGoalDistance of its handle (no
// direction to point along).
Metrics measure_motion(const MotionFrames& motion, std::span<const Plant> plants,
                       std::span<const Goal> goals, const MetricOptions& options = {});

// The pop ratio of every handle of the model, in the model's order: where a motion pops, not only
// how much. Throws the errors of measure_motion for the motion.
std::vector<HandlePop> handle_pop_ratios(const MotionFrames& motion);

// "goal_error_mm=0.41 goal_error_deg=none skate_mm=0.12 skate_p95_mm=0.30 penetration_mm=0.00
// float_mm=0.80 limit_violations=0 pop_ratio=1.43 com_outside_frames=0 jerk_p95=12.50": the keys in
// this order, two decimals, `none` where absent. Commands print it after their own fields.
std::string format_metrics(const Metrics& m);

// metrics.json: "frames", the keys of format_metrics (four decimals, null where absent) and
// "goals", one object per goal result; two-space indentation, a final newline, the same bytes
// for the same metrics.
std::string metrics_json(const Metrics& m);

}  // namespace shaker::quality
