// Checks a style against the rules every style obeys (bodyparts, joint limits, ordering of
// key-times and keys, footsteps, canonical-time intervals, duplicate names) and, when given, the
// requirements of its motion model (key-time names in order, required base motions and
// annotations, handedness). Motion models register their requirements; this module knows none.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "skeleton/character_model.h"
#include "style/style.h"
#include "style/style_locations.h"

namespace shaker {

enum class AnnotationShape { kScalar, kVector, kPoint };

struct AnnotationRequirement {
  std::string name;
  AnnotationShape shape = AnnotationShape::kScalar;
};

// What a motion model asks of every style written for it (thesis 5.1.1.2, 5.1.3).
struct MotionModelRequirements {
  std::string motion_model;
  std::vector<std::string> key_times;              // the key-time names, in order
  std::vector<std::string> base_motions;           // base motions every style has (empty: any)
  std::vector<AnnotationRequirement> annotations;  // annotations every base motion carries
  bool handedness = false;                         // every base motion says left or right
};

// Findings beyond this many are counted, not kept: the last finding then says how many more
// there were.
inline constexpr size_t kMaxStyleFindings = 1000;

// Every finding (up to kMaxStyleFindings), in file order when `where` (from the parser) is given;
// each carries its file:line:column then, or a path such as "base motion 'check', key 3" otherwise.
// Empty when the style is valid. `requirements` adds its motion model's rules.
std::vector<Error> validate_style(const Style& style, const CharacterModel& model,
                                  const MotionModelRequirements* requirements = nullptr,
                                  const StyleLocations* where = nullptr);

// Throws the first finding of validate_style.
void check_style(const Style& style, const CharacterModel& model,
                 const MotionModelRequirements* requirements = nullptr);

// The process-wide table motion models register their requirements in (replacing an earlier
// registration of the same motion model). Thread-safe.
void register_motion_model_requirements(MotionModelRequirements requirements);
std::optional<MotionModelRequirements> find_motion_model_requirements(
    std::string_view motion_model);

// The bodyparts a goal on a handle of `bodypart` may move: that bodypart and its ancestors up to,
// not including, the root, the handle's bodypart first. The root and the legs never move for a
// goal, so the feet stay where the key's other values put them.
std::vector<int> key_goal_chain(const CharacterModel& model, int bodypart);

// Bounds of the generic rules.
inline constexpr double kMaxStyleFps = 1000.0;
inline constexpr double kMinKeySpacing = 1e-6;      // seconds between successive keys
inline constexpr double kMaxRootTranslation = 1e4;  // metres
inline constexpr double kMaxStyleSeconds = 1e5;     // |time| of any key, key-time or footstep
inline constexpr double kMaxGoalDistance = 100.0;   // metres: each coordinate of a goal's target

}  // namespace shaker
