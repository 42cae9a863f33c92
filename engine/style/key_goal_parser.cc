// A key's `goal` line: `goal HANDLE X Y Z` (a position) or `goal HANDLE aim X Y Z [axis X Y Z]`.
#include "style/style_syntax.h"

namespace shaker::style_syntax {

namespace {

std::vector<std::string> handle_names(const CharacterModel& m) {
  std::vector<std::string> names;
  for (const Handle& h : m.handles()) names.push_back(h.name);
  return names;
}

}  // namespace

KeyGoal parse_key_goal(const Cursor& c, const StyleLine& l, KeyGoalLocations& where) {
  KeyGoal g;
  where.goal = c.at(l, 0);
  where.handle = c.at(l, 1);
  const int h = l.tokens.size() > 1 ? c.model().find_handle(l.tokens[1].text) : -1;
  if (h < 0) {
    c.expected(l, 1, "a handle name",
               l.tokens.size() > 1 ? did_you_mean(l.tokens[1].text, handle_names(c.model()))
                                   : std::string());
  }
  const Handle& handle = c.model().handles()[h];
  g.handle = {handle.name, handle.bodypart, handle.point};
  size_t i = 2;
  if (i < l.tokens.size() && !Cursor::looks_like_number(l.tokens[i].text)) {
    g.kind = c.keyword(l, i, kKeyGoalKindWords, "a target point or a goal kind").value;
    ++i;
  }
  const std::string& name = handle.name;
  where.target = c.at(l, i);
  if (g.kind == KeyGoalKind::kPosition) {
    g.target = c.vec3(l, i, name + "'s target (metres in the actor's frame)");
    c.expect_end(l, i + 3, "the goal's target");
    return g;
  }
  g.target = c.vec3(l, i, "the point " + name + " aims at (metres in the actor's frame)");
  i += 3;
  if (i < l.tokens.size()) {
    if (l.tokens[i].text != "axis") c.expected(l, i, "'axis' or end of line after the aim target");
    where.axis = c.at(l, i + 1);
    const std::string part = c.model().bodypart(handle.bodypart).name;
    g.axis = c.vec3(l, i + 1, "the aiming axis in " + part + "'s frame");
    c.expect_end(l, i + 4, "the aiming axis");
  }
  return g;
}

}  // namespace shaker::style_syntax
