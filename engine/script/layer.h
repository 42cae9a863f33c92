// Layering (thesis 6.2): an action performed on top of the actions of level 0, on the
// bodypart-groups it takes. Per group a combination method — replace (the layer's motion),
// blend (with a weight: (1 - w) underlying + w layer) or differential (the layer's change since
// its start added onto the underlying, at a weight); a start method (6.2.3.1) placing either the
// layer's start or its goal on the underlying action's timeline; and (script.h) the stream of
// its actions.
// When the layer ends, a resumption (6.2.3.3) hands its groups back to the motion beneath.
// The static half: what the script says. layer_placement.h places it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "clip/clip.h"
#include "style/style.h"

namespace shaker::script {

enum class LayerCombination { kReplace, kBlend, kDifferential };
const char* layer_combination_name(LayerCombination c);

// One group a layer takes. A weight of 0 takes nothing: the group stays the underlying's.
struct LayerGroup {
  int group = 0;
  LayerCombination combination = LayerCombination::kReplace;
  double weight = 1.0;  // kBlend, kDifferential; kReplace is weight 1
  bool operator==(const LayerGroup&) const = default;
};

// What of the layer a start method places: its first frame, or its goal (its achieve-goal).
enum class LayerAnchor { kStart, kGoal };

// Where on the underlying action's timeline (thesis 6.2.3.1).
enum class LayerTime {
  kOffset,           // `value` seconds after the underlying action begins
  kCanonical,        // the underlying action's canonical time `value` (or its key-time `key_time`)
  kAbsolute,         // animation time `value`
  kClosestApproach,  // when the underlying motion brings `handle` closest to `target`
  kLeastVelocity,    // when `handle`'s velocity in the underlying motion is least
};

struct LayerStart {
  LayerAnchor anchor = LayerAnchor::kStart;
  LayerTime time = LayerTime::kOffset;
  double value = 0.0;
  std::string key_time;  // kCanonical by name ("land")
  std::string handle;    // kClosestApproach, kLeastVelocity: "R_Hand.palm"
  Vec3 target{0.0};      // kClosestApproach: in the underlying action's frame at its start
  bool operator==(const LayerStart&) const = default;
};

// How a layer sits on level 0 (script.h's ScriptLayer adds its stream of actions).
struct LayerSpec {
  int under = 0;  // the level-0 action it is layered on (index into Script::actions)
  std::vector<LayerGroup> groups;
  bool groups_given = false;  // the script named them (groups=), rather than the defaults
  LayerStart start;
  bool operator==(const LayerSpec&) const = default;
};

// A hold (thesis 6.3.2): groups kept in the pose a level-0 action reached, across the actions
// after it, until released — a hand still on the door handle through a peer and a shrug.
struct HoldSpec {
  int action = 0;  // the level-0 action whose pose is held
  GroupSet groups = kNoGroups;
  std::string at;            // its key-time held; empty: its achieve-goal
  std::optional<int> until;  // released at the end of this level-0 action; unset: never
  bool operator==(const HoldSpec&) const = default;
};

// Groups a layer gives back, while it plays, to a level-0 action that began beneath it
// (layer_handback.h): their resumption from the layer to that action.
struct LayerHandback {
  int action = 0;  // the level-0 action taking the groups back
  GroupSet groups = kNoGroups;
  TimeInterval resumption;
};

// What the director made of a layer (layer_placement.h): its level in the rough-cut, the groups
// it took, and its spans in animation time.
struct PlacedLayer {
  int level = 0;
  GroupSet groups = kNoGroups;
  double anchor = 0.0;         // where its start method put its start or goal
  TimeInterval transition_in;  // from the underlying into the layer, ending at its achieve-goal
  TimeInterval body;           // the layer as its groups' motion
  TimeInterval resumption;     // back to the underlying, from its release-goal
  ClipPtr motion;              // its motion model's, before it is combined with the underlying
  // The level-0 action beneath it as it lets go: the one it was layered on, or the one that
  // followed when that ended first (layer_handback.h).
  int under = 0;
  // The groups level-0 actions beginning beneath it while it plays took back (layer_handback.h).
  std::vector<LayerHandback> handbacks;
};

// The words a layered action takes besides its model's parameters.
inline constexpr const char* kLayerWords[] = {"start", "groups"};
// And the words of a hold, on the action whose pose is held: hold=GROUPS (replace, weight 1),
// hold-at=KEY-TIME, hold-until=N (the action, from 1, at whose end it is released).
inline constexpr const char* kHoldWords[] = {"hold", "hold-at", "hold-until"};
bool is_layer_word(std::string_view name);

// "goal:1.5", "0.5", "canonical:land", "at:2", "goal:closest:R_Hand.palm:0.4,0.8,2",
// "least-velocity:R_Hand.palm". Throws shaker::Error listing the forms, with the closest
// handle name for an unknown handle.
LayerStart parse_layer_start(std::string_view text, const CharacterModel& model);
// "Left_Arm,Head_Neck:blend:0.5,Waist:differential:1" (method replace and weight 1 unless
// given). Throws for an unknown group (with the closest name), method or weight outside [0, 1],
// and a group named twice.
std::vector<LayerGroup> parse_layer_groups(std::string_view text, const CharacterModel& model);
// The groups a layer takes by default: every group but the root's and the legs' (those carry
// the underlying motion's support).
std::vector<LayerGroup> default_layer_groups(const CharacterModel& model);
// What the layer gets of `spec.groups` on an action of style `underlying`, by the style's
// importance tags (thesis 6.2.1: a motion lower in the stack keeps the groups its goals need).
// A group the script asked for that the style keeps — exclusive, or shared under replace — is
// refused: the layer could not do what it was asked, and a silently different motion would
// hide it. A default group the style keeps is left to the underlying motion. Throws
// shaker::Error naming the group, its importance and the underlying style.
std::vector<LayerGroup> granted_groups(const LayerSpec& spec, const Style& underlying,
                                       const CharacterModel& model);

// The groups with weight > 0.
GroupSet taken_groups(const std::vector<LayerGroup>& groups);

// The start methods, one line each, for `shaker describe`.
std::vector<std::string> layer_start_forms();

}  // namespace shaker::script
