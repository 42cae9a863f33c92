#include "script/action_words.h"

#include <algorithm>
#include <charconv>
#include <iterator>

#include "core/error.h"

namespace shaker::script {

namespace {

motion::ParameterSetting parse_setting(const motion::MotionModelEntry& e, const std::string& name,
                                       std::string_view text, const CharacterModel& model) {
  const motion::ParameterDecl* d = motion::find_decl(e.parameters, name);
  if (!d) {
    std::vector<std::string> names;
    for (const motion::ParameterDecl& p : e.parameters) names.push_back(p.name);
    for (const char* r : kReservedParameters) names.push_back(r);
    throw Error("motion model '" + e.name + "' has no parameter '" + name + "'" +
                did_you_mean(name, names));
  }
  return {name, motion::parse_value(*d, text, model)};
}

}  // namespace

void add_setting(Script& s, ScriptAction& a, const std::string& name, std::string_view text) {
  const motion::MotionModelEntry& entry = motion::motion_model_entry(a.action.motion_model);
  if (is_reserved_parameter(name)) {
    set_script_parameter(a, int(s.actions.size()), s, name, text, s.actor);
  } else {
    a.action.settings.push_back(parse_setting(entry, name, text, *s.actor.character));
  }
}

namespace {

void set_hold_word(HoldSpec& h, const std::string& name, std::string_view value,
                   const CharacterModel& model) {
  if (name == "hold") {
    const std::vector<LayerGroup> groups = parse_layer_groups(value, model);
    for (const LayerGroup& g : groups) {
      if (g.combination != LayerCombination::kReplace)
        throw Error("hold: a hold keeps the pose; expected GROUP,GROUP,..., found " +
                    describe_token(value));
    }
    h.groups = taken_groups(groups);
  } else if (name == "hold-at") {
    h.at = std::string(value);
  } else {
    int n = 0;
    const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || p != value.data() + value.size() || n < 1)
      throw Error("hold-until: expected the number of a later action (from 1), found " +
                  describe_token(value));
    h.until = n - 1;
  }
}

}  // namespace

void add_hold_word(Script& s, int action, const std::string& name, std::string_view value) {
  auto it = std::find_if(s.holds.begin(), s.holds.end(),
                         [&](const HoldSpec& h) { return h.action == action; });
  if (it == s.holds.end()) {
    s.holds.emplace_back().action = action;
    it = s.holds.end() - 1;
  }
  set_hold_word(*it, name, value, *s.actor.character);
}

bool is_hold_word(std::string_view name) {
  return std::find(std::begin(kHoldWords), std::end(kHoldWords), name) != std::end(kHoldWords);
}

void add_action(Script& s, const ActionWords& w) {
  const motion::MotionModelEntry& entry = motion::motion_model_entry(w.model);
  ScriptAction a;
  a.action = {entry.name, w.style, {}};
  const int index = int(s.actions.size());
  for (const std::string& arg : w.settings) {
    const size_t eq = arg.find('=');
    if (eq == std::string::npos) throw Error("expected NAME=VALUE, found '" + arg + "'");
    const std::string name = arg.substr(0, eq);
    const std::string_view value = std::string_view(arg).substr(eq + 1);
    if (is_hold_word(name)) {
      try {
        add_hold_word(s, index, name, value);
      } catch (const Error& hold) {
        // hold=2 may mean a hold-duration: say both.
        std::string as_parameter;
        try {
          add_setting(s, a, name, value);
        } catch (const Error& e) {
          as_parameter = std::string(e.what()) + "; as a hold (hold=GROUP,...): ";
        }
        throw Error(as_parameter + hold.what());
      }
    } else {
      add_setting(s, a, name, value);
    }
  }
  for (const HoldSpec& h : s.holds) {
    if (h.action == index && h.groups == kNoGroups)
      throw Error("hold-at and hold-until need hold=GROUPS: the groups held");
  }
  s.actions.push_back(std::move(a));
}

void add_layer(Script& s, const ActionWords& w) {
  if (s.actions.empty())
    throw Error("'" + w.model + "' is layered ('and') on nothing: a layer follows an action");
  const motion::MotionModelEntry& entry = motion::motion_model_entry(w.model);
  if (w.layer_then && (s.layers.empty() || s.layers.back().spec.under + 1 != int(s.actions.size())))
    throw Error("'" + w.model + "' continues a layer's stream, but no layer is on action " +
                std::to_string(s.actions.size()) + " ('" + s.actions.back().action.motion_model +
                "') to continue");
  ScriptLayer layer;
  layer.spec.under = int(s.actions.size()) - 1;
  layer.spec.groups = default_layer_groups(*s.actor.character);
  ScriptAction a;
  a.action = {entry.name, w.style, {}};
  for (const std::string& arg : w.settings) {
    const size_t eq = arg.find('=');
    if (eq == std::string::npos) throw Error("expected NAME=VALUE, found '" + arg + "'");
    const std::string name = arg.substr(0, eq);
    const std::string_view value = std::string_view(arg).substr(eq + 1);
    if (name == "start" && w.layer_then) {
      a.layer_start = parse_layer_start(value, *s.actor.character);
    } else if (name == "start") {
      layer.spec.start = parse_layer_start(value, *s.actor.character);
    } else if (name == "groups" && w.layer_then) {
      throw Error(
          "parameter 'groups': a layer's later action plays on the groups its first "
          "action took; set groups= there");
    } else if (name == "groups") {
      layer.spec.groups = parse_layer_groups(value, *s.actor.character);
      layer.spec.groups_given = true;
    } else if (name == "start-position" || name == "start-facing") {
      throw Error("parameter '" + name + "': a layered action starts where the motion " +
                  "beneath it is; it cannot set the actor's start");
    } else {
      add_setting(s, a, name, value);
    }
  }
  if (w.layer_then) {
    s.layers.back().actions.push_back(std::move(a));
    return;
  }
  layer.actions.push_back(std::move(a));
  s.layers.push_back(std::move(layer));
}

Script make_script(const ActorModel& actor, const std::vector<ActionWords>& actions) {
  Script s;
  s.actor = actor;
  for (const ActionWords& w : actions) {
    if (w.layered) {
      add_layer(s, w);
    } else {
      add_action(s, w);
    }
  }
  return s;
}

ActionWords action_words(const std::string& line, const std::string& style) {
  ActionWords w;
  w.style = style;
  size_t at = 0;
  while (at < line.size()) {
    const size_t space = line.find(' ', at);
    const std::string word = line.substr(at, space - at);
    if (w.model.empty()) {
      w.model = word;
    } else {
      w.settings.push_back(word);
    }
    at = space == std::string::npos ? line.size() : space + 1;
  }
  return w;
}

}  // namespace shaker::script
