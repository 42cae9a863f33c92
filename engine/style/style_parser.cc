#include "style/style_parser.h"

#include <fstream>
#include <sstream>

#include "style/style_syntax.h"
#include "style/style_validator.h"

namespace shaker {

namespace {

using style_syntax::Cursor;

// A single-valued line (`style`, `fps`, ...) given twice.
[[noreturn]] void duplicate_line(const Cursor& c, const StyleLine& l, const std::string& key,
                                 const SourceLocation& first) {
  c.expected(l, 0, "a single '" + key + "' line",
             " (the first is at line " + std::to_string(first.line) + ")");
}

void parse_transition(Cursor& c, const StyleLine& open, TransitionPreferences& t,
                      StyleLocations& where) {
  c.expect_end(open, 1, "'transition'");
  SourceLocation seen[4];
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    const int k =
        c.word(l, 0, {"duration", "geometry", "enter", "exit", "end"}, "a transition key");
    if (k == 4) {
      c.expect_end(l, 1, "'end'");
      return;
    }
    if (seen[k].line > 0) duplicate_line(c, l, std::string(l.tokens[0].text), seen[k]);
    seen[k] = c.at(l, 0);
    if (k == 0) {
      t.duration = TransitionDuration(
          1 + c.word(l, 1, {"constant", "fast-as-possible", "proportional"}, "a duration method"));
    } else if (k == 1) {
      t.geometry =
          TransitionGeometry(1 + c.word(l, 1, {"blend", "pose-to-pose"}, "a geometry method"));
    } else {
      const double v = c.number(l, 1, "a canonical time");
      (k == 2 ? t.enter : t.exit) = v;
      (k == 2 ? where.transition_enter : where.transition_exit) = c.at(l, 1);
    }
    c.expect_end(l, 2, "the " + std::string(l.tokens[0].text) + " value");
  }
  c.expected_at_end_of_file("'end' closing 'transition' (line " + std::to_string(open.number) +
                            ")");
}

void parse_defaults(Cursor& c, const StyleLine& open, std::vector<ParameterDefault>& out,
                    StyleLocations& where) {
  c.expect_end(open, 1, "'defaults'");
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    if (l.tokens[0].text == "end") {
      c.expect_end(l, 1, "'end'");
      return;
    }
    ParameterDefault d;
    d.name = c.name(l, 0, "a parameter name or 'end'");
    if (l.tokens.size() == 2 && !Cursor::looks_like_number(l.tokens[1].text)) {
      d.word = c.name(l, 1, "the value of '" + d.name + "'");
    } else {
      for (size_t i = 1; i < l.tokens.size() && i < 4; ++i) {
        d.values.push_back(c.number(l, i, "a value of '" + d.name + "'"));
      }
      if (d.values.empty())
        c.expected(l, 1, "a value of '" + d.name + "' (1 or 3 numbers, or a word)");
      if (d.values.size() == 2)
        c.expected(l, 3, "a third value of '" + d.name + "' (1 or 3 numbers)");
      c.expect_end(l, 4, "the 3 values of '" + d.name + "'");
    }
    where.defaults.push_back(c.at(l, 0));
    out.push_back(std::move(d));
  }
  c.expected_at_end_of_file("'end' closing 'defaults' (line " + std::to_string(open.number) + ")");
}

void parse_invariant(Cursor& c, const StyleLine& open, std::vector<Invariant>& out,
                     StyleLocations& where) {
  Invariant inv;
  InvariantLocations loc;
  inv.name = c.name(open, 1, "an invariant name");
  loc.header = c.at(open, 1);
  c.expect_end(open, 2, "the invariant's name");
  SourceLocation seen[5];
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    const int k =
        c.word(l, 0, {"kind", "handle", "target", "axis", "during", "end"}, "an invariant key");
    if (k == 5) {
      c.expect_end(l, 1, "'end'");
      const char* missing = seen[0].line == 0   ? "a 'kind' line"
                            : seen[1].line == 0 ? "a 'handle' line"
                            : seen[4].line == 0 ? "a 'during FROM TO' line"
                            : (inv.kind == InvariantKind::kAim && !inv.target) ? "a 'target' line"
                                                                               : nullptr;
      if (missing) {
        c.expected(l, 0, std::string(missing) + " in invariant '" + inv.name + "'");
      }
      where.invariants.push_back(loc);
      out.push_back(std::move(inv));
      return;
    }
    if (seen[k].line > 0) duplicate_line(c, l, std::string(l.tokens[0].text), seen[k]);
    seen[k] = c.at(l, 0);
    size_t i = 1;
    switch (k) {
      case 0:
        inv.kind =
            InvariantKind(c.word(l, 1, {"position", "orientation", "aim"}, "an invariant kind"));
        i = 2;
        break;
      case 1:
        loc.handle = c.at(l, 1);
        inv.handle = c.body_point(l, i);
        break;
      case 2:
        loc.target = c.at(l, 1);
        inv.target = c.body_point(l, i);
        break;
      case 3:
        inv.axis = c.vec3(l, 1, "the aim axis");
        i = 4;
        break;
      case 4:
        inv.from = c.number(l, 1, "the canonical time the invariant starts");
        inv.to = c.number(l, 2, "the canonical time the invariant ends");
        loc.from = c.at(l, 1);
        loc.to = c.at(l, 2);
        i = 3;
        break;
    }
    c.expect_end(l, i, "the " + std::string(l.tokens[0].text) + " value");
  }
  c.expected_at_end_of_file("'end' closing invariant '" + inv.name + "' (line " +
                            std::to_string(open.number) + ")");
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
  SourceLocation seen_transition, seen_defaults;
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    const int k = c.word(l, 0,
                         {"style", "motion-model", "character", "transition", "defaults",
                          "invariant", "base-motion"},
                         "a style key");
    switch (k) {
      case 0:
      case 1:
      case 2: {
        SourceLocation& loc = k == 0 ? where.name : k == 1 ? where.motion_model : where.character;
        if (loc.line > 0) duplicate_line(c, l, std::string(l.tokens[0].text), loc);
        std::string& field = k == 0 ? s.name : k == 1 ? s.motion_model : s.character;
        field = c.name(l, 1,
                       k == 0   ? "a style name"
                       : k == 1 ? "a motion-model name"
                                : "a character class");
        loc = c.at(l, 1);
        c.expect_end(l, 2, "the name");
        if (k == 2 && s.character != model.class_name()) {
          c.expected(l, 1, "character class '" + model.class_name() + "'");
        }
        break;
      }
      case 3:
        if (seen_transition.line > 0) duplicate_line(c, l, "transition", seen_transition);
        seen_transition = c.at(l, 0);
        parse_transition(c, l, s.transition, where);
        break;
      case 4:
        if (seen_defaults.line > 0) duplicate_line(c, l, "defaults", seen_defaults);
        seen_defaults = c.at(l, 0);
        parse_defaults(c, l, s.defaults, where);
        break;
      case 5:
        parse_invariant(c, l, s.invariants, where);
        break;
      case 6:
        where.base_motions.emplace_back();
        s.base_motions.push_back(style_syntax::parse_base_motion(c, l, where.base_motions.back()));
        break;
    }
  }
  if (where.name.line == 0) c.expected_at_end_of_file("a 'style NAME' line");
  if (where.motion_model.line == 0) c.expected_at_end_of_file("a 'motion-model NAME' line");
  if (where.character.line == 0) c.expected_at_end_of_file("a 'character CLASS' line");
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(SourceLocation{path, 0, 0}, "cannot open the style file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(SourceLocation{path, 0, 0}, "cannot read the style file");
  if (size_t(size) > kMaxStyleBytes) {
    throw Error(SourceLocation{path, 1, 1},
                "expected at most " + std::to_string(kMaxStyleBytes >> 20) +
                    " MiB of style text, found " + std::to_string(size) + " bytes");
  }
  std::string text(size_t(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  if (!in) throw Error(SourceLocation{path, 0, 0}, "cannot read the style file");
  return parse_style_located(text, path, model);
}

Style load_style(const std::string& path, const CharacterModel& model) {
  return load_style_located(path, model).style;
}

}  // namespace shaker
