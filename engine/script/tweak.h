// Tweaks (thesis 7.4.2): what the user adds to the director's result by hand, each attached to an
// action (of level 0, or of a layer's stream) in its canonical time so that it follows the
// action when the timing changes —
// a keyframe (a joint's or group's rotation, the root's offset, held at one instant), an IK
// constraint (a handle nailed over a canonical span or at an instant), a time adjustment (the
// action's canonical-to-real mapping shifted or scaled locally: a monotone time-warp between
// rough-cut and final-cut) and a warp adjustment (a space-warp offset through which the motion
// passes, fading out at the action's neighbouring key-times, 7.4.2.3's propagation barriers).
// None runs a motion model: tweak_cleanup.h applies them in the clean-up alone.
// The static half, as the script holds it; parse_tweak reads the command-line form.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "skeleton/character_model.h"

namespace shaker::script {

enum class TweakKind { kKey, kNail, kTime, kWarp };
const char* tweak_kind_name(TweakKind kind);

struct Tweak {
  TweakKind kind = TweakKind::kKey;
  int action = 0;  // the level-0 action it is attached to (index into Script::actions)
  // Set: attached to a layered action instead — layer `*layer` (index into Script::layers), its
  // stream's action `action`.
  std::optional<int> layer;
  double at = 0.0;  // canonical time: the key, the warp, the nail's or the time span's start
  std::optional<double> until;  // nail, time: the span's canonical end; unset: an instant
  // key, warp: a joint (bodypart) or bodypart-group name (a group's first joint, nearest the
  // root); nail: a handle ("R_Hand.palm").
  std::string target;
  Vec3 rotate{0.0};           // key, warp: rotation vector in degrees, in the joint's frame
  Vec3 offset{0.0};           // key, warp: root translation in metres (the root's joint/group)
  std::optional<Vec3> point;  // nail: world point; unset: where the rough-cut has it at `at`
  double shift = 0.0;         // time: seconds the instant at `at` plays later (or earlier)
  double scale = 1.0;         // time: [at, until] lasts `scale` times as long
  bool operator==(const Tweak&) const = default;
};

// The fields each kind takes, for `shaker describe` and messages: "key: action at target ...".
struct TweakForm {
  TweakKind kind;
  const char* name;
  const char* fields;
  const char* meaning;
};
std::span<const TweakForm> tweak_forms();

// The fields every kind may take, by name, as scene files and `tweak=` spell them.
inline constexpr const char* kTweakFields[] = {"kind",   "action", "at",    "until", "target",
                                               "rotate", "offset", "point", "shift", "scale"};

// "key:2:1.5:R_Elbow:rotate=0,30,0", "nail:1:0.5..1:R_Hand.palm:point=0.3,1.1,0.6",
// "time:1:1:shift=0.2", "time:1:0..1:scale=1.5", "warp:2:1:Waist:offset=0,0.05,0",
// "key:L1:1.5:L_Elbow:rotate=0,20,0" (layer 1's action; "L1.2": its stream's second).
// KIND:ACTION(from 1, or LLAYER[.N]):AT[..UNTIL][:TARGET][:FIELD=VALUE ...]. Throws
// shaker::Error naming the forms, and the closest kind, field, joint, group or handle name for
// an unknown one.
Tweak parse_tweak(std::string_view text, const CharacterModel& model);

// Checks what needs no performance: a kind's target (the closest name for an unknown one), its
// fields, finite values, a span that does not end before it starts. Throws shaker::Error.
void check_tweak(const Tweak& tweak, const CharacterModel& model);

// Only the target: a known handle for a nail, joint or group for a key or warp, none for a time
// adjustment. Throws shaker::Error with the closest name.
void check_tweak_target(const Tweak& tweak, const CharacterModel& model);

// What the tweak is attached to, for messages: "action 2", "layer 1's action 1".
std::string tweak_action_name(const Tweak& tweak);

// The bodypart a key or warp acts on: the joint named, or the first joint of the group named.
int tweak_bodypart(const Tweak& tweak, const CharacterModel& model);

}  // namespace shaker::script
