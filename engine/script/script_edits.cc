#include "script/script_edits.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "script/action_words.h"
#include "script/director.h"

namespace shaker::script {

namespace {

// The unrounded seconds of the current action's exit, as transition_start places it.
double exit_seconds(const PerformedAction& a, double fps) { return transition_start(a, 0.0, fps); }

// A level-0 index past `after` moved one on, to the same action after the insertion.
void shift(int& index, int after) {
  if (index > after) ++index;
}

// `action` inserted after level-0 action `after`: what the script attaches to its later actions
// (layers, holds, tweaks) follows them to their new indices; a layer on the current action
// stays on it, and placement moves it onto what lies beneath it later (layer_placement.h).
Script inserted(const Script& script, int after, ScriptAction action) {
  Script out = script;
  out.actions.insert(out.actions.begin() + after + 1, std::move(action));
  for (ScriptLayer& l : out.layers) shift(l.spec.under, after);
  for (HoldSpec& h : out.holds) {
    shift(h.action, after);
    if (h.until) shift(*h.until, after);
  }
  for (Tweak& t : out.tweaks)
    if (!t.layer) shift(t.action, after);
  return out;
}

}  // namespace

int current_action(const ActorState& performance, double t) {
  if (performance.actions.empty()) throw Error("the actor has performed no action");
  int current = 0;
  for (size_t i = 0; i < performance.actions.size(); ++i)
    if (performance.actions[i].window.start <= t) current = int(i);
  return current;
}

Script interrupt_action(const Script& script, const ActorState& performance, double t,
                        ScriptAction action, double fps) {
  const int i = current_action(performance, t);
  const PerformedAction& cur = performance.actions[size_t(i)];
  const double at = std::round(t * fps) / fps;
  if (at <= cur.window.start) {
    throw Error("cannot interrupt action " + std::to_string(i + 1) + " ('" +
                cur.action.motion_model + "') at " + format_number(at) + " s: it begins at " +
                format_number(cur.window.start) + " s");
  }
  action.exit_offset = std::min(at, cur.interval.end) - exit_seconds(cur, fps);
  action.not_before = at > cur.interval.end ? std::optional<double>(at) : std::nullopt;
  return inserted(script, i, std::move(action));
}

Script start_after_current(const Script& script, const ActorState& performance, double t,
                           ScriptAction action, double fps) {
  const int i = current_action(performance, t);
  const PerformedAction& cur = performance.actions[size_t(i)];
  if (exit_seconds(cur, fps) >= std::round(t * fps) / fps) return inserted(script, i, action);
  return interrupt_action(script, performance, t, std::move(action), fps);
}

void set_action_parameter(Script& script, int index, const std::string& name,
                          std::string_view value) {
  if (index < 0 || size_t(index) >= script.actions.size())
    throw Error("no action " + std::to_string(index + 1) + " in the script");
  Script prefix = script;
  prefix.actions.resize(size_t(index));
  ScriptAction a = script.actions[size_t(index)];
  std::erase_if(a.action.settings,
                [&](const motion::ParameterSetting& s) { return s.name == name; });
  add_setting(prefix, a, name, value);
  script.actions[size_t(index)] = std::move(a);
}

}  // namespace shaker::script
