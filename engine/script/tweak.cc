#include "script/tweak.h"

#include <charconv>
#include <cmath>

#include "core/error.h"
#include "style/style_keywords.h"

namespace shaker::script {

namespace {

constexpr double kMaxCanonical = 1000.0;  // no action has more key-times
constexpr double kMaxShift = 60.0;        // seconds
constexpr double kMaxScale = 100.0;
constexpr double kMaxDegrees = 360.0;
constexpr double kMaxMetres = 100.0;

inline constexpr Keyword<TweakKind> kKindWords[] = {
    {"key", TweakKind::kKey},
    {"nail", TweakKind::kNail},
    {"time", TweakKind::kTime},
    {"warp", TweakKind::kWarp},
};

constexpr TweakForm kForms[] = {
    {TweakKind::kKey, "key", "action at target (joint or group) rotate=X,Y,Z offset=X,Y,Z",
     "a keyframe: the joint (a group's first joint) rotated by `rotate` degrees from what the "
     "motion has at canonical time `at` — and the root moved by `offset` metres — held exactly "
     "there by the clean-up, which warps the motion around it out to the action's key-times"},
    {TweakKind::kNail, "nail", "action at until target (handle) point=X,Y,Z",
     "an IK constraint: the handle nailed at `point` (world metres; unset: where the motion has "
     "it at `at`) over canonical times at..until, or at the instant `at`"},
    {TweakKind::kTime, "time", "action at until shift=S scale=K",
     "a time adjustment: the instant at canonical `at` plays S seconds later, the action's "
     "key-times either side kept; or the span at..until lasts K times as long, what follows "
     "later by the difference"},
    {TweakKind::kWarp, "warp", "action at target (joint or group) rotate=X,Y,Z offset=X,Y,Z",
     "a warp adjustment: the motion passes through that offset at canonical `at`, the offset "
     "fading to none at the action's key-times either side (its propagation barriers)"},
};

std::vector<std::string> kind_names() {
  std::vector<std::string> out;
  for (const auto& k : kKindWords) out.push_back(k.word);
  return out;
}

std::string forms_text() {
  std::string out;
  for (const TweakForm& f : kForms) out += "\n  " + std::string(f.name) + ": " + f.fields;
  return out;
}

Error tweak_error(const std::string& why) {
  return Error("tweak: " + why + "; expected KIND:ACTION:AT[..UNTIL][:TARGET][:FIELD=VALUE...]" +
               ", one of:" + forms_text());
}

double number(std::string_view field, std::string_view s, double limit) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v) || std::abs(v) > limit)
    throw Error("tweak " + std::string(field) + ": expected a number in " + format_number(-limit) +
                ".." + format_number(limit) + ", found " + describe_token(s));
  return v;
}

Vec3 vector(std::string_view field, std::string_view s, double limit) {
  Vec3 v{0.0};
  for (int i = 0; i < 3; ++i) {
    const size_t comma = s.find(',');
    if ((i < 2) != (comma != std::string_view::npos))
      throw Error("tweak " + std::string(field) + ": expected X,Y,Z, found " + describe_token(s));
    v[i] = number(field, s.substr(0, comma), limit);
    s = comma == std::string_view::npos ? "" : s.substr(comma + 1);
  }
  return v;
}

std::vector<std::string_view> split(std::string_view s, char c) {
  std::vector<std::string_view> out;
  for (size_t at = 0;;) {
    const size_t next = s.find(c, at);
    out.push_back(s.substr(at, next - at));
    if (next == std::string_view::npos) return out;
    at = next + 1;
  }
}

void set_field(Tweak& t, std::string_view name, std::string_view value) {
  if (name == "rotate") {
    t.rotate = vector(name, value, kMaxDegrees);
  } else if (name == "offset") {
    t.offset = vector(name, value, kMaxMetres);
  } else if (name == "point") {
    t.point = vector(name, value, kMaxMetres);
  } else if (name == "shift") {
    t.shift = number(name, value, kMaxShift);
  } else if (name == "scale") {
    t.scale = number(name, value, kMaxScale);
  } else {
    const std::vector<std::string> fields = {"rotate", "offset", "point", "shift", "scale"};
    throw Error("tweak: unknown field " + describe_token(name) + did_you_mean(name, fields) +
                " (fields: rotate, offset, point, shift, scale)");
  }
}

// "2" (level 0's action 2), "L1" (layer 1's first action), "L1.2" (its second): the action's
// index from 0, and the layer's in `layer`.
int action_number(std::string_view text, std::optional<int>& layer) {
  auto from_one = [&](std::string_view s) {
    const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
    const double v = digits ? number("action", s, 1e6) : 0.0;
    if (v < 1.0)
      throw tweak_error("expected an action number from 1 (or LLAYER[.N]), found " +
                        describe_token(text));
    return int(v) - 1;
  };
  if (text.empty() || text.front() != 'L') return from_one(text);
  const size_t dot = text.find('.');
  layer = from_one(text.substr(1, dot == std::string_view::npos ? dot : dot - 1));
  return dot == std::string_view::npos ? 0 : from_one(text.substr(dot + 1));
}

}  // namespace

std::string tweak_action_name(const Tweak& t) {
  return (t.layer ? "layer " + std::to_string(*t.layer + 1) + "'s action " : "action ") +
         std::to_string(t.action + 1);
}

void check_tweak_target(const Tweak& t, const CharacterModel& m) {
  if (t.kind == TweakKind::kTime) {
    if (!t.target.empty())
      throw Error("tweak time: takes no target, found " + describe_token(t.target));
    return;
  }
  if (t.target.empty())
    throw Error("tweak " + std::string(tweak_kind_name(t.kind)) + ": needs a target, " +
                (t.kind == TweakKind::kNail ? "a handle (R_Hand.palm)"
                                            : "a joint or a bodypart-group (R_Bicep, Right_Arm)"));
  if (t.kind == TweakKind::kNail) {
    if (m.find_handle(t.target) >= 0) return;
    std::vector<std::string> handles;
    for (const Handle& h : m.handles()) handles.push_back(h.name);
    throw Error("tweak nail: unknown handle " + describe_token(t.target) +
                did_you_mean(t.target, handles));
  }
  if (m.find_bodypart(t.target) >= 0 || m.find_group(t.target) >= 0) return;
  std::vector<std::string> names = m.bodypart_names();
  names.insert(names.end(), m.group_names().begin(), m.group_names().end());
  throw Error("tweak " + std::string(tweak_kind_name(t.kind)) + ": unknown joint or group " +
              describe_token(t.target) + did_you_mean(t.target, names));
}

const char* tweak_kind_name(TweakKind kind) { return keyword_of(kKindWords, kind, "?"); }

std::span<const TweakForm> tweak_forms() { return kForms; }

int tweak_bodypart(const Tweak& t, const CharacterModel& m) {
  const int b = m.find_bodypart(t.target);
  if (b >= 0) return b;
  return m.group_members(m.group_index(t.target)).front();
}

void check_tweak(const Tweak& t, const CharacterModel& m) {
  const char* kind = tweak_kind_name(t.kind);
  if (t.action < 0 || (t.layer && *t.layer < 0))
    throw Error("tweak " + std::string(kind) + ": expected an action from 1");
  for (double v : {t.at, t.until.value_or(0.0), t.shift, t.scale}) {
    if (!std::isfinite(v)) throw Error("tweak " + std::string(kind) + ": a value is not finite");
  }
  if (!is_finite(t.rotate) || !is_finite(t.offset) || (t.point && !is_finite(*t.point)))
    throw Error("tweak " + std::string(kind) + ": a value is not finite");
  if (t.at < 0.0 || t.at > kMaxCanonical)
    throw Error("tweak " + std::string(kind) + ": canonical time " + format_number(t.at) +
                " is negative or beyond any action's");
  if (t.until && *t.until < t.at)
    throw Error("tweak " + std::string(kind) + ": the span " + format_number(t.at) + ".." +
                format_number(*t.until) + " ends before it starts");
  check_tweak_target(t, m);
  const bool moves = t.kind == TweakKind::kKey || t.kind == TweakKind::kWarp;
  if (moves && t.until)
    throw Error("tweak " + std::string(kind) + ": an instant, it takes no span (..until)");
  if (moves && glm::length(t.offset) > 0.0 && m.bodypart(tweak_bodypart(t, m)).parent >= 0)
    throw Error("tweak " + std::string(kind) + ": 'offset' moves the root; " +
                describe_token(t.target) + " is not the root's joint or group");
  if (t.kind == TweakKind::kTime) {
    if (!(t.scale > 0.0))
      throw Error("tweak time: scale must be above 0, found " + format_number(t.scale));
    if ((t.shift != 0.0) == (t.scale != 1.0))
      throw Error("tweak time: expected one of shift=S (an instant) or scale=K (a span)");
    if (t.scale != 1.0 && !t.until) throw Error("tweak time: scale=K needs a span AT..UNTIL");
    if (t.shift != 0.0 && t.until) throw Error("tweak time: shift=S moves an instant, not a span");
  }
}

Tweak parse_tweak(std::string_view text, const CharacterModel& model) {
  const std::vector<std::string_view> parts = split(text, ':');
  if (parts.size() < 3) throw tweak_error("found " + describe_token(text));
  Tweak t;
  const auto* kind = find_keyword(kKindWords, parts[0]);
  if (!kind)
    throw tweak_error("unknown kind " + describe_token(parts[0]) +
                      did_you_mean(parts[0], kind_names()));
  t.kind = kind->value;
  t.action = action_number(parts[1], t.layer);
  const size_t dots = parts[2].find("..");
  t.at = number("at", parts[2].substr(0, dots), kMaxCanonical);
  if (dots != std::string_view::npos)
    t.until = number("until", parts[2].substr(dots + 2), kMaxCanonical);
  for (size_t i = 3; i < parts.size(); ++i) {
    const size_t eq = parts[i].find('=');
    if (eq == std::string_view::npos) {
      if (!t.target.empty()) throw tweak_error("two targets");
      t.target = std::string(parts[i]);
    } else {
      set_field(t, parts[i].substr(0, eq), parts[i].substr(eq + 1));
    }
  }
  check_tweak(t, model);
  return t;
}

}  // namespace shaker::script
