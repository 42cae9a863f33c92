#include "script/layer.h"

#include <charconv>
#include <cmath>

#include "core/error.h"
#include "motion/parameter.h"
#include "style/style_keywords.h"

namespace shaker::script {

namespace {

constexpr double kMaxLayerTime = 600.0;  // seconds or canonical time, either way

inline constexpr Keyword<LayerCombination> kCombinationWords[] = {
    {"replace", LayerCombination::kReplace},
    {"blend", LayerCombination::kBlend},
    {"differential", LayerCombination::kDifferential},
};

inline constexpr Keyword<LayerTime> kTimeWords[] = {
    {"offset", LayerTime::kOffset},
    {"canonical", LayerTime::kCanonical},
    {"at", LayerTime::kAbsolute},
    {"closest", LayerTime::kClosestApproach},
    {"least-velocity", LayerTime::kLeastVelocity},
};

const char* kStartForms[] = {
    "start=S | start=offset:S        the layer begins S seconds after the underlying action does",
    "start=canonical:C|KEY-TIME      at the underlying action's canonical time (or key-time name)",
    "start=at:T                      at animation time T seconds",
    "start=closest:HANDLE:X,Y,Z      when the underlying motion brings HANDLE closest to X,Y,Z "
    "(the underlying action's frame)",
    "start=least-velocity:HANDLE     when HANDLE moves slowest in the underlying motion",
    "start=goal:FORM                 any form above, placing the layer's goal (its achieve-goal) "
    "there instead of its start: goal:1.5, goal:canonical:land, goal:closest:...",
};

std::optional<double> number(std::string_view s) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Error start_error(std::string_view text, const std::string& why) {
  std::string forms;
  for (const char* f : kStartForms) forms += "\n  " + std::string(f);
  return Error("start: " + why + ", found " + describe_token(text) + "; expected one of:" + forms);
}

double start_number(std::string_view whole, std::string_view text) {
  const std::optional<double> v = number(text);
  if (!v || std::abs(*v) > kMaxLayerTime)
    throw start_error(whole, "expected a number in -600..600");
  return *v;
}

std::string checked_handle(std::string_view whole, std::string_view name, const CharacterModel& m) {
  if (m.find_handle(name) >= 0) return std::string(name);
  std::vector<std::string> names;
  for (const Handle& h : m.handles()) names.push_back(h.name);
  throw start_error(whole,
                    "unknown handle '" + std::string(name) + "'" + did_you_mean(name, names));
}

Vec3 point(std::string_view whole, std::string_view text, const CharacterModel& m) {
  motion::ParameterDecl d;
  d.name = "start";
  d.type = motion::ParameterType::kPosition;
  try {
    return motion::parse_value(d, text, m).vector;
  } catch (const Error& e) {
    throw start_error(whole, std::string("the target: ") + e.what());
  }
}

// One form without the goal: prefix.
void parse_time(std::string_view whole, std::string_view text, const CharacterModel& m,
                LayerStart& s) {
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    s.time = LayerTime::kOffset;
    s.value = start_number(whole, text);
    return;
  }
  const std::string_view head = text.substr(0, colon), rest = text.substr(colon + 1);
  const Keyword<LayerTime>* k = find_keyword(kTimeWords, head);
  if (!k) {
    std::vector<std::string> names = {"goal"};
    for (const auto& w : kTimeWords) names.push_back(w.word);
    throw start_error(
        whole, "unknown start method '" + std::string(head) + "'" + did_you_mean(head, names));
  }
  s.time = k->value;
  switch (s.time) {
    case LayerTime::kOffset:
    case LayerTime::kAbsolute:
      s.value = start_number(whole, rest);
      return;
    case LayerTime::kCanonical:
      if (number(rest)) {
        s.value = start_number(whole, rest);
        if (s.value < 0.0) throw start_error(whole, "a canonical time is at least 0");
      } else if (rest.empty()) {
        throw start_error(whole, "expected a canonical time or a key-time name");
      } else {
        s.key_time = std::string(rest);
      }
      return;
    case LayerTime::kLeastVelocity:
      s.handle = checked_handle(whole, rest, m);
      return;
    case LayerTime::kClosestApproach: {
      const size_t c = rest.find(':');
      if (c == std::string_view::npos) throw start_error(whole, "expected closest:HANDLE:X,Y,Z");
      s.handle = checked_handle(whole, rest.substr(0, c), m);
      s.target = point(whole, rest.substr(c + 1), m);
      return;
    }
  }
}

}  // namespace

const char* layer_combination_name(LayerCombination c) {
  return keyword_of(kCombinationWords, c, "?");
}

bool is_layer_word(std::string_view name) {
  for (const char* w : kLayerWords) {
    if (name == w) return true;
  }
  return false;
}

LayerStart parse_layer_start(std::string_view text, const CharacterModel& model) {
  LayerStart s;
  std::string_view rest = text;
  if (rest.rfind("goal:", 0) == 0) {
    s.anchor = LayerAnchor::kGoal;
    rest.remove_prefix(5);
  }
  parse_time(text, rest, model, s);
  return s;
}

std::vector<LayerGroup> parse_layer_groups(std::string_view text, const CharacterModel& m) {
  std::vector<LayerGroup> out;
  GroupSet seen = kNoGroups;
  size_t at = 0;
  while (at <= text.size()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    const std::string_view item = text.substr(at, comma - at);
    at = comma + 1;
    const size_t c1 = item.find(':');
    const std::string_view name = item.substr(0, c1);
    LayerGroup g;
    g.group = m.find_group(name);
    if (g.group < 0)
      throw Error("groups: unknown bodypart-group " + describe_token(name) +
                  did_you_mean(name, m.group_names()));
    if (has_group(seen, g.group))
      throw Error("groups: bodypart-group '" + std::string(name) + "' named twice");
    seen |= group_bit(g.group);
    if (c1 != std::string_view::npos) {
      const std::string_view tail = item.substr(c1 + 1);
      const size_t c2 = tail.find(':');
      const std::string_view method = tail.substr(0, c2);
      const Keyword<LayerCombination>* k = find_keyword(kCombinationWords, method);
      if (!k) {
        std::vector<std::string> names;
        for (const auto& w : kCombinationWords) names.push_back(w.word);
        throw Error("groups: '" + std::string(name) + "': expected replace|blend|differential" +
                    ", found " + describe_token(method) + did_you_mean(method, names));
      }
      g.combination = k->value;
      if (c2 != std::string_view::npos) {
        const std::optional<double> w = number(tail.substr(c2 + 1));
        if (!w || *w < 0.0 || *w > 1.0 || g.combination == LayerCombination::kReplace)
          throw Error("groups: '" + std::string(name) + "': expected a weight in 0..1 after " +
                      "blend or differential, found " + describe_token(tail.substr(c2 + 1)));
        g.weight = *w;
      }
    }
    out.push_back(g);
  }
  return out;
}

std::vector<LayerGroup> default_layer_groups(const CharacterModel& m) {
  std::vector<LayerGroup> out;
  for (int g = 0; g < m.group_count(); ++g) {
    const std::string& n = m.group_name(g);
    if (m.parent_group(g) < 0 || n.find("Leg") != std::string::npos) continue;
    out.push_back({g, LayerCombination::kReplace, 1.0});
  }
  return out;
}

std::vector<LayerGroup> granted_groups(const LayerSpec& spec, const Style& underlying,
                                       const CharacterModel& m) {
  std::vector<LayerGroup> out;
  for (const LayerGroup& g : spec.groups) {
    const GroupImportance i = underlying.importance_of(m.group_name(g.group));
    const bool kept =
        i == GroupImportance::kExclusive ||
        (i == GroupImportance::kShared && g.combination == LayerCombination::kReplace);
    if (!kept || g.weight == 0.0) {
      out.push_back(g);
    } else if (spec.groups_given) {
      throw Error("groups: '" + m.group_name(g.group) + "' is " + group_importance_name(i) +
                  " to the underlying style '" + underlying.motion_model + "/" + underlying.name +
                  "' (its importance tags)" +
                  (i == GroupImportance::kShared ? ": blend or differential it, not replace" : ""));
    }
  }
  return out;
}

GroupSet taken_groups(const std::vector<LayerGroup>& groups) {
  GroupSet s = kNoGroups;
  for (const LayerGroup& g : groups) {
    if (g.weight > 0.0) s |= group_bit(g.group);
  }
  return s;
}

std::vector<std::string> layer_start_forms() {
  return std::vector<std::string>(std::begin(kStartForms), std::end(kStartForms));
}

}  // namespace shaker::script
