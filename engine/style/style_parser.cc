#include "style/style_parser.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/text_file.h"
#include "style/style_syntax.h"
#include "style/style_validator.h"

namespace shaker {

namespace {

using style_syntax::Cursor;
using style_syntax::FirstSeen;

enum class TransitionKey { kDuration, kGeometry, kResolve, kTime, kEnd };
constexpr Keyword<TransitionKey> kTransitionKeys[] = {
    {"duration", TransitionKey::kDuration}, {"geometry", TransitionKey::kGeometry},
    {"resolve", TransitionKey::kResolve},   {"enter", TransitionKey::kTime},
    {"exit", TransitionKey::kTime},         {"end", TransitionKey::kEnd},
};

// `geometry warp-named GROUP...`: the groups it warps, at least one; the other methods none.
// Returns the index after the line's last value.
size_t parse_geometry(Cursor& c, const StyleLine& l, TransitionPreferences& t,
                      StyleLocations& where) {
  t.geometry = c.keyword(l, 1, kTransitionGeometryWords, "a geometry method").value;
  if (t.geometry != TransitionGeometry::kWarpNamed) return 2;
  if (l.tokens.size() < 3) c.expected(l, 2, "the bodypart-groups 'warp-named' warps");
  for (size_t i = 2; i < l.tokens.size(); ++i) {
    t.warp_groups.push_back(c.name(l, i, "a bodypart-group name"));
    where.transition_warp_groups.push_back(c.at(l, i));
  }
  return l.tokens.size();
}

void parse_transition(Cursor& c, const StyleLine& open, TransitionPreferences& t,
                      StyleLocations& where) {
  c.expect_end(open, 1, "'transition'");
  FirstSeen<std::string_view> seen;  // enter and exit share a key, so key by the word
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    const Keyword<TransitionKey>& k = c.keyword(l, 0, kTransitionKeys, "a transition key");
    if (k.value == TransitionKey::kEnd) {
      c.expect_end(l, 1, "'end'");
      return;
    }
    seen.once(c, l, k.word);
    size_t values_end = 2;
    switch (k.value) {
      case TransitionKey::kDuration:
        t.duration = c.keyword(l, 1, kTransitionDurationWords, "a duration method").value;
        break;
      case TransitionKey::kGeometry:
        values_end = parse_geometry(c, l, t, where);
        break;
      case TransitionKey::kResolve:
        t.resolve = c.keyword(l, 1, kTransitionResolveWords, "a resolve method").value;
        break;
      case TransitionKey::kTime:
        if (const TransitionTime* time = find_keyword(kTransitionTimes, k.word)) {
          (t.*time->value).emplace(c.number(l, 1, "a canonical time"));
          where.*time->where = c.at(l, 1);
        }
        break;
      case TransitionKey::kEnd:
        break;
    }
    c.expect_end(l, values_end, "the " + std::string(k.word) + " value");
  }
  c.expected_at_end_of_file("'end' closing 'transition' (line " + std::to_string(open.number) +
                            ")");
}

void parse_defaults(Cursor& c, const StyleLine& open, std::vector<ParameterDefault>& out,
                    StyleLocations& where) {
  c.expect_end(open, 1, "'defaults'");
  const size_t lines = c.lines_before_end();
  out.reserve(lines);
  where.defaults.reserve(lines);
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    if (l.tokens[0].text == "end") {
      c.expect_end(l, 1, "'end'");
      return;
    }
    ParameterDefault d;
    d.name = c.name(l, 0, "a parameter name or 'end'");
    // Messages are composed only on error: this loop runs once per line of a 10^6-line block.
    if (l.tokens.size() == 2 && !Cursor::looks_like_number(l.tokens[1].text)) {
      d.word = c.name(l, 1, "the value of '" + d.name + "'");
    } else {
      d.values.reserve(std::min<size_t>(l.tokens.size() - 1, 3));
      for (size_t i = 1; i < l.tokens.size() && i < 4; ++i) {
        d.values.push_back(c.number(l, i, [&] { return "a value of '" + d.name + "'"; }));
      }
      if (d.values.empty())
        c.expected(l, 1, "a value of '" + d.name + "' (1 or 3 numbers, or a word)");
      if (d.values.size() == 2)
        c.expected(l, 3, "a third value of '" + d.name + "' (1 or 3 numbers)");
      c.expect_end(l, 4, [&] { return "the 3 values of '" + d.name + "'"; });
    }
    where.defaults.push_back(c.at(l, 0));
    out.push_back(std::move(d));
  }
  c.expected_at_end_of_file("'end' closing 'defaults' (line " + std::to_string(open.number) + ")");
}

// `importance ... end`: one `GROUP free|shared|exclusive` line each (the groups checked by the
// validator, which knows the character's names).
void parse_importance(Cursor& c, const StyleLine& open, std::vector<ImportanceTag>& out,
                      StyleLocations& where) {
  c.expect_end(open, 1, "'importance'");
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    if (l.tokens[0].text == "end") {
      c.expect_end(l, 1, "'end'");
      return;
    }
    ImportanceTag t;
    t.group = c.name(l, 0, "a bodypart-group or 'end'");
    t.importance = c.keyword(l, 1, kGroupImportanceWords, "an importance").value;
    c.expect_end(l, 2, "the importance");
    where.importance.push_back(c.at(l, 0));
    out.push_back(std::move(t));
  }
  c.expected_at_end_of_file("'end' closing 'importance' (line " + std::to_string(open.number) +
                            ")");
}

enum class InvariantKey { kKind, kHandle, kTarget, kAxis, kDuring, kEnd };
constexpr Keyword<InvariantKey> kInvariantKeys[] = {
    {"kind", InvariantKey::kKind},     {"handle", InvariantKey::kHandle},
    {"target", InvariantKey::kTarget}, {"axis", InvariantKey::kAxis},
    {"during", InvariantKey::kDuring}, {"end", InvariantKey::kEnd},
};

// The `end` of an invariant: the lines it cannot do without.
void finish_invariant(const Cursor& c, const StyleLine& l, const Invariant& inv,
                      const FirstSeen<InvariantKey>& seen) {
  c.expect_end(l, 1, "'end'");
  const char* missing = !seen.has(InvariantKey::kKind)     ? "a 'kind' line"
                        : !seen.has(InvariantKey::kHandle) ? "a 'handle' line"
                        : !seen.has(InvariantKey::kDuring) ? "a 'during FROM TO' line"
                        : (inv.kind == InvariantKind::kAim && !inv.target) ? "a 'target' line"
                                                                           : nullptr;
  if (missing) c.expected(l, 0, std::string(missing) + " in invariant '" + inv.name + "'");
}

// One line of an invariant block; returns the index just past its values.
size_t parse_invariant_line(const Cursor& c, const StyleLine& l, InvariantKey key, Invariant& inv,
                            InvariantLocations& loc) {
  size_t i = 1;
  switch (key) {
    case InvariantKey::kKind:
      inv.kind = c.keyword(l, 1, kInvariantKindWords, "an invariant kind").value;
      return 2;
    case InvariantKey::kHandle:
      loc.handle = c.at(l, 1);
      inv.handle = c.body_point(l, i);
      return i;
    case InvariantKey::kTarget:
      loc.target = c.at(l, 1);
      inv.target = c.body_point(l, i);
      return i;
    case InvariantKey::kAxis:
      inv.axis = c.vec3(l, 1, "the aim axis");
      return 4;
    case InvariantKey::kDuring:
      inv.from = c.number(l, 1, "the canonical time the invariant starts");
      inv.to = c.number(l, 2, "the canonical time the invariant ends");
      loc.from = c.at(l, 1);
      loc.to = c.at(l, 2);
      return 3;
    case InvariantKey::kEnd:
      break;
  }
  return i;
}

void parse_invariant(Cursor& c, const StyleLine& open, std::vector<Invariant>& out,
                     StyleLocations& where) {
  Invariant inv;
  InvariantLocations loc;
  inv.name = c.name(open, 1, "an invariant name");
  loc.header = c.at(open, 1);
  c.expect_end(open, 2, "the invariant's name");
  FirstSeen<InvariantKey> seen;
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    const Keyword<InvariantKey>& k = c.keyword(l, 0, kInvariantKeys, "an invariant key");
    if (k.value == InvariantKey::kEnd) {
      finish_invariant(c, l, inv, seen);
      where.invariants.push_back(loc);
      out.push_back(std::move(inv));
      return;
    }
    seen.once(c, l, k.value);
    const size_t i = parse_invariant_line(c, l, k.value, inv, loc);
    c.expect_end(l, i, "the " + std::string(k.word) + " value");
  }
  c.expected_at_end_of_file("'end' closing invariant '" + inv.name + "' (line " +
                            std::to_string(open.number) + ")");
}

enum class StyleKey {
  kName,  // style, motion-model, character: one name each (kNameLines)
  kTransition,
  kDefaults,
  kImportance,
  kInvariant,
  kBaseMotion,
};
constexpr Keyword<StyleKey> kStyleKeys[] = {
    {"style", StyleKey::kName},          {"motion-model", StyleKey::kName},
    {"character", StyleKey::kName},      {"transition", StyleKey::kTransition},
    {"defaults", StyleKey::kDefaults},   {"importance", StyleKey::kImportance},
    {"invariant", StyleKey::kInvariant}, {"base-motion", StyleKey::kBaseMotion},
};

// The top-level lines that give one name, each required: the field they set, where the file
// gave it, and how messages call it and the line.
struct NameLine {
  const char* word;
  std::string Style::*field;
  SourceLocation StyleLocations::*where;
  const char* what;
  const char* form;
};
constexpr NameLine kNameLines[] = {
    {"style", &Style::name, &StyleLocations::name, "a style name", "style NAME"},
    {"motion-model", &Style::motion_model, &StyleLocations::motion_model, "a motion-model name",
     "motion-model NAME"},
    {"character", &Style::character, &StyleLocations::character, "a character class",
     "character CLASS"},
};

void parse_name_line(const Cursor& c, const StyleLine& l, const NameLine& n, ParsedStyle& out) {
  std::string& field = out.style.*n.field;
  field = c.name(l, 1, n.what);
  out.where.*n.where = c.at(l, 1);
  c.expect_end(l, 2, "the name");
  if (n.field == &Style::character && field != c.model().class_name()) {
    c.expected(l, 1, "character class '" + c.model().class_name() + "'");
  }
}

}  // namespace

ParsedStyle parse_style_syntax(std::string_view text, const std::string& file,
                               const CharacterModel& model) {
  Cursor c(text, file, model);
  ParsedStyle out;
  Style& s = out.style;
  StyleLocations& where = out.where;
  where.start = {file, 1, 1};
  s.character.clear();
  FirstSeen<std::string_view> seen;  // the lines a style gives once, by keyword
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    const Keyword<StyleKey>& k = c.keyword(l, 0, kStyleKeys, "a style key");
    switch (k.value) {
      case StyleKey::kName:
        seen.once(c, l, k.word);
        parse_name_line(c, l, *find_keyword(kNameLines, k.word), out);
        break;
      case StyleKey::kTransition:
        seen.once(c, l, k.word);
        parse_transition(c, l, s.transition, where);
        break;
      case StyleKey::kDefaults:
        seen.once(c, l, k.word);
        parse_defaults(c, l, s.defaults, where);
        break;
      case StyleKey::kImportance:
        seen.once(c, l, k.word);
        parse_importance(c, l, s.importance, where);
        break;
      case StyleKey::kInvariant:
        parse_invariant(c, l, s.invariants, where);
        break;
      case StyleKey::kBaseMotion:
        where.base_motions.emplace_back();
        s.base_motions.push_back(style_syntax::parse_base_motion(c, l, where.base_motions.back()));
        break;
    }
  }
  for (const NameLine& n : kNameLines) {
    if (!seen.has(n.word)) {
      c.expected_at_end_of_file("a '" + std::string(n.form) + "' line");
    }
  }
  if (s.base_motions.empty()) c.expected_at_end_of_file("at least one 'base-motion NAME' block");
  return out;
}

ParsedStyle parse_style_located(std::string_view text, const std::string& file,
                                const CharacterModel& model) {
  ParsedStyle p = parse_style_syntax(text, file, model);
  const std::vector<Error> errors = validate_style(p.style, model, nullptr, &p.where);
  if (!errors.empty()) throw errors.front();
  return p;
}

Style parse_style(std::string_view text, const std::string& file, const CharacterModel& model) {
  return parse_style_located(text, file, model).style;
}

ParsedStyle load_style_located(const std::string& path, const CharacterModel& model) {
  return parse_style_located(read_text_file(path, "style", kMaxStyleBytes), path, model);
}

Style load_style(const std::string& path, const CharacterModel& model) {
  return load_style_located(path, model).style;
}

}  // namespace shaker
