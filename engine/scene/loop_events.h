// DIR/events.jsonl (docs/events.md): what happened in a scene's world, one JSON object a line in
// time order — the contacts, the grasps and releases made, the triggers that fired
// ({"t": 3.4667, "type": "trigger", "name": "box-dodges", "actions": [..]}), the re-syntheses
// they caused ({"t": 3.4667, "type": "resynthesis", "actor": "hero", "from": 3.4667}) and the
// actions that failed their goals. At one time: connections, contacts, failures, triggers,
// re-syntheses (each the cause of the next).
#pragma once

#include <string>

#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::scene {

std::string trigger_line(const FiredRecord& fired);
std::string resynthesis_line(const ResynthesisRecord& r);
std::string failure_line(const FailureRecord& f, const std::string& actor);

std::string events_jsonl(const SceneModel& scene, const SceneBodies& bodies);

}  // namespace shaker::scene
