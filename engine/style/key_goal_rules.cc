// The rules on a key's goals (docs/style-format.md, "Goals"): known handles, bounded targets, one
// goal per handle, and a bodypart on each goal's chain that the key leaves free to move.
#include <algorithm>
#include <cmath>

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

bool given(const PoseKey& key, int bodypart) {
  return std::any_of(key.joints.begin(), key.joints.end(),
                     [&](const JointValue& j) { return j.bodypart == bodypart; });
}

// Every bodypart the goal may move is given in the key: then nothing can move for it.
std::string chain_given(const CharacterModel& m, const PoseKey& key, const KeyGoal& g) {
  const std::vector<int> chain = key_goal_chain(m, g.handle.bodypart);
  if (std::any_of(chain.begin(), chain.end(), [&](int b) { return !given(key, b); })) return "";
  std::string names;
  for (int b : chain) names += (names.empty() ? "" : ", ") + m.bodypart(b).name;
  return "expected a bodypart " + g.handle.handle + "'s goal may move (" + names +
         "), found every one given in this key";
}

}  // namespace

void check_key_goals(const PoseKey& key, const CharacterModel& m,
                     const std::vector<KeyGoalLocations>* where, const std::string& path,
                     Report& r) {
  for (size_t i = 0; i < key.goals.size(); ++i) {
    const KeyGoal& g = key.goals[i];
    const KeyGoalLocations* at = item(where, i);
    const SourceLocation* handle = at ? &at->handle : nullptr;
    if (!known_handle(m, g.handle)) {
      r.add(handle, path,
            "expected a handle of the " + m.class_name() + " as the goal's handle, found '" +
                g.handle.handle + "'");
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
    for (size_t j = 0; j < i; ++j) {
      if (key.goals[j].handle.handle == g.handle.handle) {
        r.add(handle, path,
              "expected one goal per handle in a key, found " + g.handle.handle + " a second time");
        break;
      }
    }
    const std::string busy = chain_given(m, key, g);
    if (!busy.empty()) r.add(handle, path, busy);
  }
}

}  // namespace style_rules
}  // namespace shaker
