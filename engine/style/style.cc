#include "style/style.h"

#include "style/style_keywords.h"

namespace shaker {

const Annotation* BaseMotion::find_annotation(std::string_view n) const {
  for (const Annotation& a : annotations) {
    if (a.name == n) return &a;
  }
  return nullptr;
}

bool BaseMotion::has_goals() const {
  for (const PoseKey& k : keys) {
    if (!k.goals.empty()) return true;
  }
  return false;
}

bool Style::has_goals() const {
  for (const BaseMotion& b : base_motions) {
    if (b.has_goals()) return true;
  }
  return false;
}

const BaseMotion* Style::find_base_motion(std::string_view n) const {
  for (const BaseMotion& b : base_motions) {
    if (b.name == n) return &b;
  }
  return nullptr;
}

const char* handedness_name(Handedness h) { return keyword_of(kHandednessWords, h, "?"); }

const char* invariant_kind_name(InvariantKind k) { return keyword_of(kInvariantKindWords, k, "?"); }

const char* key_goal_kind_name(KeyGoalKind k) {
  return k == KeyGoalKind::kPosition ? "position" : keyword_of(kKeyGoalKindWords, k, "?");
}

const char* transition_duration_name(TransitionDuration d) {
  return d == TransitionDuration::kUnspecified ? "unspecified"
                                               : keyword_of(kTransitionDurationWords, d, "?");
}

const char* transition_geometry_name(TransitionGeometry g) {
  return g == TransitionGeometry::kUnspecified ? "unspecified"
                                               : keyword_of(kTransitionGeometryWords, g, "?");
}

const char* group_importance_name(GroupImportance i) {
  return keyword_of(kGroupImportanceWords, i, "?");
}

GroupImportance Style::importance_of(std::string_view group) const {
  for (const ImportanceTag& t : importance)
    if (t.group == group) return t.importance;
  return GroupImportance::kFree;
}

const char* transition_resolve_name(TransitionResolve r) {
  return r == TransitionResolve::kUnspecified ? "unspecified"
                                              : keyword_of(kTransitionResolveWords, r, "?");
}

}  // namespace shaker
