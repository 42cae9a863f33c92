// The rules on a key's goals (docs/style-format.md, "Goals"): known handles, bounded targets, one
// goal per handle, and a bodypart on each goal's chain that the key leaves free to move.
#include <algorithm>
#include <cmath>

#include "style/style_lexer.h"
#include "style/style_validator.h"
#include "style/validation_report.h"

namespace shaker {

std::vector<int> key_goal_chain(const CharacterModel& m, int bodypart) {
  std::vector<int> chain;
  for (int b = bodypart; b >= 0 && m.bodypart(b).parent >= 0; b = m.bodypart(b).parent) {
    chain.push_back(b);
  }
  return chain;
}

namespace style_rules {

namespace {

bool known_handle(const CharacterModel& m, const BodyPoint& p) {
  const int h = m.find_handle(p.handle);
  return h >= 0 && m.handles()[h].bodypart == p.bodypart && m.handles()[h].point == p.point;
}

bool within(const Vec3& v, double bound) {
  return is_finite(v) && std::fabs(v.x) <= bound && std::fabs(v.y) <= bound &&
         std::fabs(v.z) <= bound;
}

std::string show_point(const Vec3& v) {
  return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")";
}

// Per bodypart, whether the key gives it.
std::vector<char> given_bodyparts(const CharacterModel& m, const PoseKey& key) {
  std::vector<char> given(size_t(m.bodypart_count()), 0);
  for (const JointValue& j : key.joints) {
    if (j.bodypart >= 0 && j.bodypart < m.bodypart_count()) given[j.bodypart] = 1;
  }
  return given;
}

// Every bodypart the goal may move is given in the key: then nothing can move for it.
std::string chain_given(const CharacterModel& m, const std::vector<char>& given, const KeyGoal& g) {
  const std::vector<int> chain = key_goal_chain(m, g.handle.bodypart);
  if (std::any_of(chain.begin(), chain.end(), [&](int b) { return !given[b]; })) return "";
  std::string names;
  for (int b : chain) names += (names.empty() ? "" : ", ") + m.bodypart(b).name;
  return "expected a bodypart " + g.handle.handle + "'s goal may move (" + names +
         "), found every one given in this key";
}

}  // namespace

void check_key_goals(const PoseKey& key, const CharacterModel& m,
                     const std::vector<KeyGoalLocations>* where, const std::string& path,
                     Report& r) {
  if (key.goals.empty()) return;
  const std::vector<char> given = given_bodyparts(m, key);
  const std::vector<char> repeated = repeated_names(
      key.goals, [](const KeyGoal& g) -> const std::string& { return g.handle.handle; });
  for (size_t i = 0; i < key.goals.size(); ++i) {
    const KeyGoal& g = key.goals[i];
    const KeyGoalLocations* at = item(where, i);
    const SourceLocation* handle = at ? &at->handle : nullptr;
    if (!known_handle(m, g.handle)) {
      r.add(handle, path,
            "expected a handle of the " + m.class_name() + " as the goal's handle, found " +
                describe_token(g.handle.handle));
      continue;
    }
    if (!within(g.target, kMaxGoalDistance)) {
      r.add(at ? &at->target : nullptr, path,
            "expected " + g.handle.handle + "'s target within +-" + show(kMaxGoalDistance) +
                " metres of the actor, found " + show_point(g.target));
    }
    const bool aim = g.kind == KeyGoalKind::kAim;
    if (aim && !(is_finite(g.axis) && glm::length(g.axis) >= 1e-9)) {
      r.add(at && at->axis.line > 0 ? &at->axis : handle, path,
            "expected a non-zero aiming axis, found " + show_point(g.axis));
    } else if (!aim && g.axis != Vec3(0.0, 0.0, 1.0)) {
      r.add(handle, path, "expected no axis on a position goal, found " + show_point(g.axis));
    }
    if (repeated[i]) {
      r.add(handle, path,
            "expected one goal per handle in a key, found " + g.handle.handle + " a second time");
    }
    const std::string busy = chain_given(m, given, g);
    if (!busy.empty()) r.add(handle, path, busy);
  }
}

}  // namespace style_rules
}  // namespace shaker
