#include "script/script.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/error.h"
#include "style/style_keywords.h"

namespace shaker::script {

namespace {

constexpr double kMaxOffset = 10.0;      // seconds either way
constexpr double kMaxTransition = 10.0;  // seconds
constexpr double kMaxPause = 60.0;       // seconds

std::optional<double> number(std::string_view s) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

template <typename E, size_t N>
std::string words(const Keyword<E> (&table)[N]) {
  std::string s;
  for (const Keyword<E>& k : table) s += (s.empty() ? "" : "|") + std::string(k.word);
  return s;
}

template <typename E, size_t N>
E word(const Keyword<E> (&table)[N], std::string_view name, std::string_view value,
       const std::string& also = "") {
  if (const Keyword<E>* k = find_keyword(table, value)) return k->value;
  std::vector<std::string> names;
  for (const Keyword<E>& k : table) names.push_back(k.word);
  throw Error("parameter '" + std::string(name) + "': expected " + words(table) + also +
              ", found " + describe_token(value) + did_you_mean(value, names));
}

double seconds(std::string_view name, std::string_view value, double lo, double hi) {
  const std::optional<double> v = number(value);
  if (!v || *v < lo || *v > hi) {
    throw Error("parameter '" + std::string(name) + "': expected seconds in " + format_number(lo) +
                ".." + format_number(hi) + ", found " + describe_token(value));
  }
  return *v;
}

void set_duration(motion::TransitionControls& t, std::string_view value) {
  if (const std::optional<double> v = number(value)) {
    t.seconds = seconds("transition-duration", value, 1e-3, kMaxTransition);
    return;
  }
  t.duration = word(kTransitionDurationWords, "transition-duration", value, "|SECONDS");
}

void set_geometry(motion::TransitionControls& t, std::string_view value) {
  constexpr std::string_view kNamed = "warp-named:";
  if (value.substr(0, kNamed.size()) == kNamed) {
    t.geometry = TransitionGeometry::kWarpNamed;
    t.warp_groups.clear();
    const std::string_view rest = value.substr(kNamed.size());
    for (size_t at = 0; !rest.empty() && at <= rest.size();) {
      const size_t plus = std::min(rest.find('+', at), rest.size());
      t.warp_groups.emplace_back(rest.substr(at, plus - at));
      at = plus + 1;
    }
    for (const std::string& g : t.warp_groups) {
      if (g.empty())
        throw Error("parameter 'transition-geometry': expected warp-named:GROUP+GROUP, found " +
                    describe_token(value));
    }
    if (t.warp_groups.empty())
      throw Error(
          "parameter 'transition-geometry': warp-named needs its groups "
          "(warp-named:GROUP+GROUP)");
    return;
  }
  t.geometry = word(kTransitionGeometryWords, "transition-geometry", value, "");
  if (t.geometry == TransitionGeometry::kWarpNamed)
    throw Error(
        "parameter 'transition-geometry': warp-named needs its groups "
        "(warp-named:GROUP+GROUP)");
}

motion::Pause pause(std::string_view value) {
  const size_t colon = value.find(':');
  const std::optional<double> c =
      colon == std::string_view::npos ? std::nullopt : number(value.substr(0, colon));
  const std::optional<double> s =
      colon == std::string_view::npos ? std::nullopt : number(value.substr(colon + 1));
  if (!c || !s || *c < 0.0 || !(*s > 0.0) || *s > kMaxPause) {
    throw Error("parameter 'pause': expected C:S (canonical time C >= 0, S seconds in 0.." +
                format_number(kMaxPause) + "), found " + describe_token(value));
  }
  return {*c, *s};
}

}  // namespace

bool is_reserved_parameter(std::string_view name) {
  for (const char* r : kReservedParameters) {
    if (name == r) return true;
  }
  return false;
}

void set_script_parameter(ScriptAction& a, int index, const Script& script, std::string_view name,
                          std::string_view value, ActorModel& actor) {
  const bool start = name == "start-position" || name == "start-facing";
  if (start && index > 0) {
    const std::string first = script.actions.empty()
                                  ? "the first action"
                                  : "'" + script.actions[0].action.motion_model + "' (action 1)";
    throw Error("parameter '" + std::string(name) + "' of action " + std::to_string(index + 1) +
                " ('" + a.action.motion_model +
                "') is where its predecessor left the actor; only the first action of the chain, " +
                first + ", sets it");
  }
  if (name == "transition-duration") {
    set_duration(a.transition, value);
  } else if (name == "transition-geometry") {
    set_geometry(a.transition, value);
  } else if (name == "transition-resolve") {
    a.transition.resolve = word(kTransitionResolveWords, name, value);
  } else if (name == "enter-offset") {
    a.transition.enter_offset = seconds(name, value, -kMaxOffset, kMaxOffset);
  } else if (name == "exit-offset") {
    a.exit_offset = seconds(name, value, -kMaxOffset, kMaxOffset);
  } else if (name == "pause") {
    a.pauses.push_back(pause(value));
  } else if (name == "start-facing") {
    const std::optional<double> deg = number(value);
    if (!deg || std::abs(*deg) > 360.0)
      throw Error("parameter 'start-facing': expected degrees in -360..360, found " +
                  describe_token(value));
    actor.start.facing = *deg * kDegToRad;
  } else if (name == "start-position") {
    std::vector<double> xyz;
    std::string_view rest = value;
    for (int i = 0; i < 3 && !rest.empty(); ++i) {
      const size_t comma = rest.find(',');
      const std::optional<double> v = number(rest.substr(0, comma));
      if (!v || std::abs(*v) > 1e4) break;
      xyz.push_back(*v);
      rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    }
    if (xyz.size() != 3 || !rest.empty())
      throw Error("parameter 'start-position': expected X,Y,Z in metres, found " +
                  describe_token(value));
    actor.start.origin = Vec3(xyz[0], xyz[1], xyz[2]);
  } else {
    throw Error("no script parameter '" + std::string(name) + "'");
  }
}

}  // namespace shaker::script
