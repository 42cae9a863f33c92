// The data model of a style (thesis 3.4.3, 5.1.1-5.1.3): one consistently performed set of base
// motions of one motion model, with their annotations (key-times, frame rate, footsteps,
// handedness, per-base-motion annotations), extra invariants, transition preferences and style
// defaults for parameters. Plain immutable data: the parser builds it, the validator checks it,
// the writer prints it, base_motion_clip() turns a base motion into a clip.
//
// Values are kept as the file writes them (degrees for joint angles, metres for the root
// translation, seconds for times) so that parse(write(s)) == s holds exactly; conversion to
// radians and quaternions happens when a base motion becomes a clip. Bodyparts are indices into
// the character model the style was parsed against.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace shaker {

// A named instant of a base motion (thesis 5.1.1.2); the motion model names them, the style
// gives their times.
struct KeyTime {
  std::string name;
  double seconds = 0.0;
  bool operator==(const KeyTime&) const = default;
};

// The footstep annotation (thesis 5.3, "Footsteps"): the times at which `foot` enters the free
// state (lift-off), heel-lock (heel-strike) and toe-lock (toe-strike); std::nullopt is the
// thesis' "not-present" (written `none`).
struct Footstep {
  int foot = -1;  // bodypart index
  std::optional<double> lift_off;
  std::optional<double> heel_strike;
  std::optional<double> toe_strike;
  bool operator==(const Footstep&) const = default;
};

enum class Handedness { kNone, kLeft, kRight };

// A per-base-motion annotation the motion model asks for: a scalar (1 value), a vector
// (3 values), or a point fixed in a bodypart's frame (bodypart >= 0, 3 values).
struct Annotation {
  std::string name;
  int bodypart = -1;
  std::vector<double> values;
  bool operator==(const Annotation&) const = default;
};

// One bodypart's native DOFs in a key: degrees for rotations (ball3: twist sx sz; hinge1: one
// angle; pivot2/elbow2: the two axis angles), and for the root (rigid6) the translation in metres
// followed by the rotation vector in degrees.
struct JointValue {
  int bodypart = 0;
  std::vector<double> dofs;
  bool operator==(const JointValue&) const = default;
};

// A point on the character: a named handle ("L_Hand.palm") or a point in a bodypart's frame.
struct BodyPoint {
  std::string handle;  // the handle's name when given by name, else empty
  int bodypart = 0;
  Vec3 point{0.0};
  bool operator==(const BodyPoint&) const = default;
};

enum class KeyGoalKind {
  kPosition,  // the handle is at `target`
  kAim,       // `axis` of the handle's bodypart, from the handle, points at `target`
};

// A handle goal in a key, given instead of joint angles: solved once by the IK when the style
// loads (ik/key_goals.h), which turns it into joint values of the bodyparts on the handle's chain
// that the key does not give (key_goal_chain in style_validator.h).
struct KeyGoal {
  KeyGoalKind kind = KeyGoalKind::kPosition;
  BodyPoint handle;          // a named handle
  Vec3 target{0.0};          // metres in the actor's frame (origin on the floor under the root)
  Vec3 axis{0.0, 0.0, 1.0};  // kAim only, in the handle's bodypart frame (+Z: Head.eyes' gaze)
  bool operator==(const KeyGoal&) const = default;
};

// A key of a keyframed base motion: some bodyparts posed at one time, and handle goals for
// others. Each bodypart's curve runs through the keys that mention it; goals mention none until
// they are resolved.
struct PoseKey {
  double time = 0.0;
  std::vector<JointValue> joints;
  std::vector<KeyGoal> goals;
  bool operator==(const PoseKey&) const = default;
};

// Sampled frames: frame i at i / fps seconds; each frame holds the native DOFs of `channels`, in
// that order (same units as JointValue). Bodyparts that are not channels stay at rest.
struct SampledCurves {
  std::vector<int> channels;
  std::vector<std::vector<double>> frames;
  bool operator==(const SampledCurves&) const = default;
};

// A base motion (thesis 5.1.1): motion curves, given either as keys or as frames, plus the
// annotations that tell the motion model what happens when.
struct BaseMotion {
  std::string name;
  double fps = 30.0;
  std::vector<KeyTime> key_times;
  std::vector<Footstep> footsteps;
  Handedness handedness = Handedness::kNone;
  std::vector<Annotation> annotations;
  std::vector<PoseKey> keys;  // keyframed curves; empty when sampled
  SampledCurves sampled;      // sampled curves; empty when keyframed

  bool is_sampled() const { return !sampled.channels.empty(); }
  bool has_goals() const;
  const Annotation* find_annotation(std::string_view name) const;
  bool operator==(const BaseMotion&) const = default;
};

enum class InvariantKind {
  kPosition,     // `handle` stays where it is in the world (or on `target`) while active
  kOrientation,  // the handle's bodypart keeps its world orientation (or `target`'s) while active
  kAim,          // `axis` of the handle's bodypart points from the handle at `target`
};

// An extra invariant a style adds (thesis 3.4.3, 5.1.1.2), active over a canonical-time
// interval so that it follows the action when the timing changes.
struct Invariant {
  std::string name;
  InvariantKind kind = InvariantKind::kPosition;
  BodyPoint handle;
  std::optional<BodyPoint> target;
  Vec3 axis{0.0, 0.0, 1.0};  // kAim only, in the handle's bodypart frame
  double from = 0.0;         // canonical time
  double to = 0.0;
  bool operator==(const Invariant&) const = default;
};

// How to compute transition durations (thesis 6.1.3.2), reduce the per-group durations to one
// (6.1.3.4) and shape the geometry (6.1.4.3); kUnspecified leaves the motion model's default.
enum class TransitionDuration { kUnspecified, kConstant, kFastAsPossible, kProportional };
enum class TransitionGeometry { kUnspecified, kBlend, kPoseToPose, kWarp, kBest, kWarpNamed };
enum class TransitionResolve { kUnspecified, kMean, kFastestLegal };

struct TransitionPreferences {
  TransitionDuration duration = TransitionDuration::kUnspecified;
  TransitionGeometry geometry = TransitionGeometry::kUnspecified;
  std::vector<std::string> warp_groups;  // kWarpNamed: the bodypart-groups it space-warps
  TransitionResolve resolve = TransitionResolve::kUnspecified;
  std::optional<double> enter;  // canonical time at which the transition into the motion ends
  std::optional<double> exit;   // canonical time from which a transition out may begin
  bool operator==(const TransitionPreferences&) const = default;
};

// A style default for a motion-model parameter (thesis 5.1.3): numbers (1 or 3) or one word
// (a boolean or an enumeration value).
struct ParameterDefault {
  std::string name;
  std::vector<double> values;
  std::string word;
  bool operator==(const ParameterDefault&) const = default;
};

// How much a motion needs a bodypart-group for its goals (thesis 6.2.1, "feasibility of
// layering"): whether a layer above it may take the group. kFree: any combination; kShared: a
// blend or a differential, which keep the motion's share of it, never a replace; kExclusive:
// no layer may take it (a walk's legs).
enum class GroupImportance { kFree, kShared, kExclusive };

struct ImportanceTag {
  std::string group;  // a bodypart-group of the character
  GroupImportance importance = GroupImportance::kFree;
  bool operator==(const ImportanceTag&) const = default;
};

struct Style {
  std::string name;
  std::string motion_model;
  std::string character = "humanoid";  // the character class the curves are authored on
  TransitionPreferences transition;
  std::vector<ParameterDefault> defaults;
  std::vector<ImportanceTag> importance;  // groups not listed are kFree
  std::vector<Invariant> invariants;
  std::vector<BaseMotion> base_motions;

  const BaseMotion* find_base_motion(std::string_view name) const;
  bool has_goals() const;  // some key of some base motion gives a goal
  GroupImportance importance_of(std::string_view group) const;  // kFree when untagged
  bool operator==(const Style&) const = default;
};

const char* handedness_name(Handedness h);
const char* invariant_kind_name(InvariantKind k);
const char* key_goal_kind_name(KeyGoalKind k);
const char* transition_duration_name(TransitionDuration d);
const char* transition_geometry_name(TransitionGeometry g);
const char* transition_resolve_name(TransitionResolve r);
const char* group_importance_name(GroupImportance i);

}  // namespace shaker
