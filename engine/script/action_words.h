// A script from the words of a command line: `MODEL [--style S] [NAME=VALUE ...]` per action
// (what `shaker act` and `shaker bench script` read, and the tests write). Values are parsed by
// each parameter's declaration; the reserved names of script/script.h go to the script.
#pragma once

#include <string>
#include <vector>

#include "script/script.h"

namespace shaker::script {

// One action as written: MODEL [--style S] [NAME=VALUE ...].
struct ActionWords {
  std::string model, style = "default";
  std::vector<std::string> settings;  // NAME=VALUE
  // Layered (`and`) on the last level-0 action before it rather than segued after it; its
  // start=... and groups=... are the layer's (script/layer.h).
  bool layered = false;
  // Layered, and the next action of the last layer's stream rather than a layer of its own: it
  // segues from the layer's last action, or starts by its own start=...; the groups are the
  // layer's.
  bool layer_then = false;
};

// The actor `actor` (at the origin facing +Z unless the first action sets its start). Throws
// shaker::Error for an unknown model or parameter (with the closest name) and a bad value.
Script make_script(const ActorModel& actor, const std::vector<ActionWords>& actions);

// One NAME=VALUE into `action`, which is to be the script's next action (a reserved name may
// set the actor's start in script.actor). Throws as make_script does.
void add_setting(Script& script, ScriptAction& action, const std::string& name,
                 std::string_view value);

// One of a hold's words (script/layer.h's kHoldWords) for level-0 action `action` of `script`,
// whose hold it makes on first use. Throws shaker::Error for a bad group list or action number.
void add_hold_word(Script& script, int action, const std::string& name, std::string_view value);
bool is_hold_word(std::string_view name);

// One more layer on the script's last level-0 action, holding this one action (with
// `layer_then`, one more action of the last layer's stream). Throws as make_script does, for a
// script with no action to layer on, and for a stream's action with groups=, or with no layer
// on the last level-0 action to continue.
void add_layer(Script& script, const ActionWords& action);

// One more action at the end of `script`.
void add_action(Script& script, const ActionWords& action);

// "reach target=0.4,1.2,0.5 hold-duration=0.5": one action's words split at spaces.
ActionWords action_words(const std::string& line, const std::string& style = "default");

}  // namespace shaker::script
