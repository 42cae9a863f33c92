#include "style/style_validator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "style/style_keywords.h"
#include "style/validation_report.h"

namespace shaker {

namespace {

using style_rules::item;
using style_rules::quoted;
using style_rules::Report;
using style_rules::show;

bool point_ok(const CharacterModel& m, const BodyPoint& p) {
  return p.bodypart >= 0 && p.bodypart < m.bodypart_count() && is_finite(p.point);
}

void check_invariants(const Style& s, const CharacterModel& m, double last_canonical,
                      const StyleLocations* w, Report& r) {
  const std::vector<char> repeated = style_rules::repeated_names(
      s.invariants, [](const Invariant& v) -> const std::string& { return v.name; });
  for (size_t i = 0; i < s.invariants.size(); ++i) {
    const Invariant& inv = s.invariants[i];
    const InvariantLocations* at = w ? item(&w->invariants, i) : nullptr;
    const std::string path = "invariant " + quoted(inv.name);
    if (!style_rules::is_style_name(inv.name)) {
      r.add(at ? &at->header : nullptr, path,
            "expected an invariant name, found " + quoted(inv.name));
    }
    if (repeated[i]) {
      r.add(at ? &at->header : nullptr, path,
            "expected a new invariant name, found " + quoted(inv.name) + " a second time");
    }
    if (!point_ok(m, inv.handle)) r.add(at ? &at->handle : nullptr, path, "expected a body point");
    if (inv.target && !point_ok(m, *inv.target)) {
      r.add(at ? &at->target : nullptr, path, "expected a body point as target");
    }
    if (inv.kind == InvariantKind::kAim) {
      if (!inv.target) r.add(at ? &at->header : nullptr, path, "expected a target to aim at");
      if (!is_finite(inv.axis) || glm::length(inv.axis) < 1e-9) {
        r.add(at ? &at->header : nullptr, path, "expected a non-zero aim axis");
      }
    }
    if (!(inv.from >= 0.0 && inv.from <= last_canonical)) {
      r.add(at ? &at->from : nullptr, path,
            "expected the start in canonical time 0 to " + show(last_canonical) + ", found " +
                show(inv.from));
    } else if (!(inv.to > inv.from && inv.to <= last_canonical)) {
      r.add(at ? &at->to : nullptr, path,
            "expected the end in canonical time after " + show(inv.from) + " and at most " +
                show(last_canonical) + ", found " + show(inv.to));
    }
  }
}

void check_transition(const TransitionPreferences& t, const CharacterModel& m,
                      double last_canonical, const StyleLocations* w, Report& r) {
  for (size_t i = 0; i < t.warp_groups.size(); ++i) {
    if (m.find_group(t.warp_groups[i]) >= 0) continue;
    r.add(w ? item(&w->transition_warp_groups, i) : nullptr, "transition",
          "expected a bodypart-group of " + m.class_name() + ", found '" + t.warp_groups[i] + "'" +
              did_you_mean(t.warp_groups[i], m.group_names()));
  }
  for (const TransitionTime& time : kTransitionTimes) {
    const std::optional<double>& v = t.*time.value;
    if (v && !(*v >= 0.0 && *v <= last_canonical)) {
      r.add(w ? &(w->*time.where) : nullptr, "transition",
            std::string("expected the ") + time.word + " time in canonical time 0 to " +
                show(last_canonical) + ", found " + show(*v));
    }
  }
  if (t.enter && t.exit && !(*t.exit >= *t.enter)) {
    r.add(w ? &w->transition_exit : nullptr, "transition",
          "expected the exit time at or after the enter time " + show(*t.enter) + ", found " +
              show(*t.exit));
  }
}

void check_defaults(const Style& s, const StyleLocations* w, Report& r) {
  const std::vector<char> repeated = style_rules::repeated_names(
      s.defaults, [](const ParameterDefault& d) -> const std::string& { return d.name; });
  for (size_t i = 0; i < s.defaults.size(); ++i) {
    const ParameterDefault& d = s.defaults[i];
    const SourceLocation* at = w ? item(&w->defaults, i) : nullptr;
    if (repeated[i]) {
      r.add(at, "defaults",
            "expected a new parameter name, found " + quoted(d.name) + " a second time");
    }
    const bool numbers = d.values.size() == 1 || d.values.size() == 3;
    const bool word = !d.word.empty() && d.values.empty() && style_rules::is_style_name(d.word);
    if (!style_rules::is_style_name(d.name) || numbers == word ||
        !std::all_of(d.values.begin(), d.values.end(), [](double x) { return std::isfinite(x); })) {
      r.add(at, "defaults",
            "expected parameter " + quoted(d.name) + " to hold 1 or 3 numbers or a word");
    }
  }
}

void check_importance(const Style& s, const CharacterModel& m, const StyleLocations* w, Report& r) {
  const std::vector<char> repeated = style_rules::repeated_names(
      s.importance, [](const ImportanceTag& t) -> const std::string& { return t.group; });
  for (size_t i = 0; i < s.importance.size(); ++i) {
    const std::string& g = s.importance[i].group;
    const SourceLocation* at = w ? item(&w->importance, i) : nullptr;
    if (m.find_group(g) < 0) {
      r.add(at, "importance",
            "expected a bodypart-group of " + m.class_name() + ", found '" + g + "'" +
                did_you_mean(g, m.group_names()));
    } else if (repeated[i]) {
      r.add(at, "importance",
            "expected a new bodypart-group, found " + quoted(g) + " a second time");
    }
  }
}

void check_requirements(const Style& s, const MotionModelRequirements& q, const StyleLocations* w,
                        Report& r) {
  if (s.motion_model != q.motion_model) {
    r.add(w ? &w->motion_model : nullptr, "",
          "expected motion model " + quoted(q.motion_model) + ", found " + quoted(s.motion_model));
    return;
  }
  std::string list;
  for (const std::string& k : q.key_times) list += (list.empty() ? "" : " ") + k;
  for (const std::string& name : q.base_motions) {
    if (!s.find_base_motion(name)) {
      std::vector<std::string> have;
      for (const BaseMotion& b : s.base_motions) have.push_back(b.name);
      r.add(w ? &w->start : nullptr, "",
            "expected base motion " + quoted(name) + " (" + q.motion_model +
                " needs it), found none" + did_you_mean(name, have));
    }
  }
  for (size_t bi = 0; bi < s.base_motions.size(); ++bi) {
    const BaseMotion& b = s.base_motions[bi];
    const BaseMotionLocations* bw = w ? item(&w->base_motions, bi) : nullptr;
    const std::string path = "base motion " + quoted(b.name);
    for (size_t i = 0; i < std::max(q.key_times.size(), b.key_times.size()); ++i) {
      const std::string want = i < q.key_times.size() ? q.key_times[i] : "";
      const std::string got = i < b.key_times.size() ? b.key_times[i].name : "";
      if (want == got) continue;
      const SourceLocation* at = bw && item(&bw->key_time_names, i) ? item(&bw->key_time_names, i)
                                                                    : (bw ? &bw->header : nullptr);
      r.add(at, path,
            "expected " +
                (want.empty() ? std::string("no more key-times") : "key-time " + quoted(want)) +
                " (" + q.motion_model + " key-times: " + list + "), found " +
                (got.empty() ? std::string("none") : quoted(got)) +
                (want.empty() || got.empty() ? std::string() : did_you_mean(got, {want})));
      break;
    }
    if (q.handedness && b.handedness == Handedness::kNone) {
      r.add(bw ? &bw->header : nullptr, path,
            "expected a 'handedness left' or 'handedness right' line (" + q.motion_model +
                " needs it), found none");
    }
    for (const AnnotationRequirement& a : q.annotations) {
      const Annotation* have = b.find_annotation(a.name);
      const char* shape = a.shape == AnnotationShape::kScalar ? "a scalar"
                          : a.shape == AnnotationShape::kVector
                              ? "a vector (3 numbers)"
                              : "a point (a bodypart and 3 numbers)";
      const bool fits = have && (a.shape == AnnotationShape::kScalar ? have->values.size() == 1
                                 : a.shape == AnnotationShape::kVector
                                     ? have->bodypart < 0 && have->values.size() == 3
                                     : have->bodypart >= 0);
      if (!fits) {
        r.add(bw ? &bw->header : nullptr, path,
              "expected annotation " + quoted(a.name) + " as " + shape + " (" + q.motion_model +
                  " needs it), found " + (have ? "another shape" : "none"));
      }
    }
  }
}

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::map<std::string, MotionModelRequirements, std::less<>>& registry() {
  static std::map<std::string, MotionModelRequirements, std::less<>> r;
  return r;
}

}  // namespace

std::vector<Error> validate_style(const Style& s, const CharacterModel& m,
                                  const MotionModelRequirements* requirements,
                                  const StyleLocations* w) {
  std::vector<Error> errors;
  Report r(errors);
  if (s.character != m.class_name()) {
    r.add(w ? &w->character : nullptr, "",
          "expected character class '" + m.class_name() + "', found " + quoted(s.character));
  }
  if (!style_rules::is_style_name(s.name)) {
    r.add(nullptr, "", "expected a style name, found " + quoted(s.name));
  }
  if (!style_rules::is_style_name(s.motion_model)) {
    r.add(nullptr, "", "expected a motion-model name, found " + quoted(s.motion_model));
  }
  if (s.base_motions.empty()) {
    r.add(w ? &w->start : nullptr, "", "expected at least one base motion, found none");
  }
  const double last_canonical =
      s.base_motions.empty() ? 0.0 : double(s.base_motions.front().key_times.size()) - 1.0;
  check_transition(s.transition, m, last_canonical, w, r);
  check_defaults(s, w, r);
  check_importance(s, m, w, r);
  check_invariants(s, m, last_canonical, w, r);
  const std::vector<char> repeated = style_rules::repeated_names(
      s.base_motions, [](const BaseMotion& b) -> const std::string& { return b.name; });
  for (size_t i = 0; i < s.base_motions.size(); ++i) {
    const BaseMotion& b = s.base_motions[i];
    const BaseMotionLocations* bw = w ? item(&w->base_motions, i) : nullptr;
    const std::string path = "base motion " + quoted(b.name);
    if (repeated[i]) {
      r.add(bw ? &bw->header : nullptr, path,
            "expected a new base-motion name, found " + quoted(b.name) + " a second time");
    }
    style_rules::check_base_motion(b, i == 0 ? nullptr : &s.base_motions.front(), m, bw, path, r);
  }
  if (requirements) check_requirements(s, *requirements, w, r);
  if (w) {
    std::stable_sort(errors.begin(), errors.end(), [](const Error& a, const Error& b) {
      const SourceLocation &x = a.where(), &y = b.where();
      return x.line != y.line ? x.line < y.line : x.column < y.column;
    });
  }
  // Located errors already name the file; the others name the style.
  for (Error& e : errors) {
    if (e.where().line == 0 && !s.name.empty())
      e = Error("style " + quoted(s.name) + ": " + e.what());
  }
  if (r.dropped() > 0) {
    const std::string more = "and " + std::to_string(r.dropped()) + " more findings (the first " +
                             std::to_string(kMaxStyleFindings) + " are shown)";
    errors.push_back(w ? Error(w->start, more) : Error("style " + quoted(s.name) + ": " + more));
  }
  return errors;
}

void check_style(const Style& style, const CharacterModel& model,
                 const MotionModelRequirements* requirements) {
  const std::vector<Error> errors = validate_style(style, model, requirements);
  if (!errors.empty()) throw errors.front();
}

void register_motion_model_requirements(MotionModelRequirements requirements) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::string name = requirements.motion_model;
  registry()[name] = std::move(requirements);
}

std::optional<MotionModelRequirements> find_motion_model_requirements(
    std::string_view motion_model) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  const auto it = registry().find(motion_model);
  if (it == registry().end()) return std::nullopt;
  return it->second;
}

}  // namespace shaker
