// The knowledge half of a transition (thesis 6.1.3, 6.1.4.3): which methods time and shape it —
// the motion model's defaults, overridden by the style's `transition` block, overridden by the
// script — and the duration and per-group geometry those methods give for one pair of motions.
// The motion itself is a clip-transition (clip/transition.h).
//
// Durations are computed per bodypart-group from own-muscles pose distances (ik/pose_distance.h)
// and reduced to one (6.1.3.4):
//   constant          the prototype transition's duration (the successor's motion from canonical
//                     0 to its `enter`);
//   proportional      the prototype's duration scaled by the ratio of the group's distance to
//                     cover to its distance in the prototype; a group that hardly moves in the
//                     prototype (under kStillFraction of its mass, in kg·m) gets the "normal
//                     movement" duration instead (R_pd: its distance covered with a peak at
//                     kNormalSpeedFraction of its mass-speed limit);
//   fast-as-possible  the shortest duration whose Hermite peak (1.5 × the mean speed) stays
//                     within the group's mass-speed limit;
// then `mean` averages the groups that move, `fastest-legal` takes the shortest and lengthens it
// until no group's peak exceeds its limit.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "clip/transition.h"
#include "motion/motion_model.h"

namespace shaker::motion {

// A group moves in a prototype (or a transition) when its pose distance is at least this
// fraction of its mass (kg·m per kg: a mean displacement of 2 cm).
inline constexpr double kStillFraction = 0.02;
// best: warp a group whose start deformation is under this fraction of its mass (6.1.4.3).
inline constexpr double kWarpFraction = 0.1;
// Peak over mean speed of a Hermite segment that starts and ends at rest.
inline constexpr double kHermitePeak = 1.5;
// A "normal movement" (R_pd) peaks at this fraction of the group's mass-speed limit: the limits
// are the fastest captured motion (punches, throws), an unhurried movement a sixth of it.
inline constexpr double kNormalSpeedFraction = 1.0 / 6.0;
// The shortest transition, in frames of the final-cut; and, unless it is fast-as-possible or
// given outright, in seconds: shorter than a third of a second, the Hermite out of a predecessor
// still moving at its exit turns it round within a few frames (a pop; Rose's transitions run
// 0.4-0.6 s).
inline constexpr int kMinTransitionFrames = 2;
inline constexpr double kMinPacedTransition = 1.0 / 3.0;

// What the script sets for the transition into an action (its reserved parameters); unset
// fields leave the style's and the model's choices.
struct TransitionControls {
  std::optional<TransitionDuration> duration;
  std::optional<double> seconds;  // the duration outright
  std::optional<TransitionGeometry> geometry;
  std::vector<std::string> warp_groups;  // geometry warp-named
  std::optional<TransitionResolve> resolve;
  double enter_offset = 0.0;  // seconds added to the successor's achieve-goal
  bool operator==(const TransitionControls&) const = default;
};

// The methods in force, none unspecified.
struct TransitionMethods {
  TransitionDuration duration = TransitionDuration::kProportional;
  TransitionGeometry geometry = TransitionGeometry::kBest;
  std::vector<std::string> warp_groups;
  TransitionResolve resolve = TransitionResolve::kMean;
  std::optional<double> seconds;
};

TransitionMethods choose_methods(const MotionModelEntry& entry, const TransitionPreferences& style,
                                 const TransitionControls& script);

struct DurationInputs {
  const CharacterModel* model = nullptr;
  GroupSet groups = kNoGroups;
  Pose start;                      // the predecessor's pose where the transition begins
  Pose end;                        // the successor's at its achieve-goal
  Pose proto_start;                // the successor's prototype transition: its first pose ...
  double proto_seconds = 0.0;      // ... and how long it takes to reach `end`'s key-time
  std::span<const double> limits;  // per group, kg·m/s (mass_speed_limits)
  double fps = 30.0;
};

struct GroupTiming {
  std::string group;
  double distance = 0.0;        // kg·m to cover
  double proto_distance = 0.0;  // kg·m the prototype covers
  double seconds = 0.0;
  bool moves = false;  // counted by the resolve
};

struct TransitionTiming {
  double seconds = 0.0;  // whole frames, at least kMinTransitionFrames (kMinPacedTransition)
  double unrounded = 0.0;
  std::vector<GroupTiming> groups;  // the groups of DurationInputs::groups
};

// Throws shaker::Error for missing inputs, a non-positive frame rate or prototype duration, and
// limits that do not cover the model's groups.
TransitionTiming transition_duration(const DurationInputs& in, const TransitionMethods& methods);

// The shortest duration at which a Hermite covering `in` keeps every group within its limit.
double fastest_legal_seconds(std::span<const GroupTiming> groups, const DurationInputs& in);

// Per group: pose-to-pose, blend or warp, as the geometry method decides (best measures the
// start deformation between the predecessor's pose and the prototype's first pose). A group
// that carries a foot, and the root that carries them, is warped whatever the method: the
// successor's footsteps were fitted to where the predecessor left the feet (motion/stance.h), and
// warping keeps them, so no transition slides a planted foot. Throws for a warp-named group the
// model lacks, with the closest name.
std::array<TransitionShape, kMaxGroups> transition_shapes(const CharacterModel& model,
                                                          const TransitionMethods& methods,
                                                          const Pose& start,
                                                          const Pose& proto_start);

// The character model's per-group mass-speed limits (kg·m/s), by group name from the table in
// mass_speed_table.cc; throws for a group the table lacks.
std::vector<double> mass_speed_limits(const CharacterModel& model);

}  // namespace shaker::motion
