// Edits of a script at an instant t of its performance (issue 14: what a trigger's actions do to
// an actor's script): interrupt the action under way at t with a new one, start one after it,
// change a parameter of one that has not begun. Each returns the edited script, whose
// re-direction from t (script/resynthesis.h) leaves every frame before t as it was; the
// performance they read is the director's as last placed.
#pragma once

#include <string>
#include <string_view>

#include "script/script.h"

namespace shaker::script {

// The action whose window holds `t` (the last whose window begins at or before it); the last
// action when t is past every window. Throws for an empty performance.
int current_action(const ActorState& performance, double t);

// `action` placed after the current action, its transition beginning at `t` (the current one
// cut there, on a frame of `fps`, even within the transition into it; an actor whose script
// has ended holds its last pose until t); the script's later actions follow it. Throws when t
// is not after the current action's window begins.
Script interrupt_action(const Script& script, const ActorState& performance, double t,
                        ScriptAction action, double fps);

// `action` placed after the current action: its transition begins at the current one's exit,
// or at `t` if that has passed.
Script start_after_current(const Script& script, const ActorState& performance, double t,
                           ScriptAction action, double fps);

// Parameter NAME of action `index` replaced (or added) with VALUE as `shaker act` writes it.
// Throws shaker::Error for an index out of range, an unknown parameter, a bad value.
void set_action_parameter(Script& script, int index, const std::string& name,
                          std::string_view value);

}  // namespace shaker::script
