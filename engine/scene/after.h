// `after = "ACTOR.ACTION.KEY-TIME + OFFSET"` (thesis 7.2.1): an action waits for another actor's
// action to reach one of its key-times (its model's names, or achieve-goal / release-goal for
// whichever key-times the model declares for them), plus an offset in seconds; the sign needs a
// space before it ("release-goal + 0.3", "look - 0.2"), since key-time names hold '-'.
#pragma once

#include <string_view>

#include "motion/motion_model.h"
#include "scene/scene_model.h"

namespace shaker::scene {

// Throws shaker::Error at `where` for text not of that form.
After parse_after(std::string_view text, const SourceLocation& where);

// The model's name of the key-time written as `written` (achieve-goal and release-goal name the
// model's own); throws at `where`, for the key `key` of action ACTOR.ACTION `action`, naming the
// closest key-time.
std::string model_key_time(const motion::MotionModelEntry& e, const std::string& action,
                           const std::string& written, const SourceLocation& where,
                           std::string_view key);

// Resolves every action's `after` against the scene's actors, their action ids and their
// models' key-times (each refused with the closest valid name); then refuses a cycle of waits
// (scene/coordination.h).
void resolve_afters(SceneModel& scene);

}  // namespace shaker::scene
