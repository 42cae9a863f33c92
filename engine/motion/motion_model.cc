#include "motion/motion_model.h"

#include "core/error.h"

namespace shaker::motion {

namespace {

void check_inputs(const ActionInputs& in, const MotionModelEntry& e, std::vector<Finding>& f) {
  if (!in.model) f.push_back({"", "no character model", true});
  if (!in.world) f.push_back({"", "no world view", true});
  if (!in.style) {
    f.push_back({"", "no style", true});
  } else if (in.style->style().motion_model != e.name) {
    f.push_back({"",
                 "style '" + in.style->name() + "' is a style of motion model '" +
                     in.style->style().motion_model + "', not '" + e.name + "'",
                 true});
  }
  const Pose& p = in.start.pose;
  bool finite = is_finite(p.root) && is_finite(in.start.frame.origin) &&
                std::isfinite(in.start.frame.facing) && std::isfinite(in.start.time);
  for (const Quat& q : p.rotations) finite = finite && is_finite(q);
  if (!finite) f.push_back({"", "the actor's starting state is not finite", true});
}

void check_settings(const ActionInputs& in, const MotionModelEntry& e, std::vector<Finding>& f) {
  std::vector<std::string> names;
  for (const ParameterDecl& d : e.parameters) names.push_back(d.name);
  for (size_t i = 0; i < in.settings.size(); ++i) {
    const ParameterSetting& s = in.settings[i];
    const ParameterDecl* d = find_decl(e.parameters, s.name);
    if (!d) {
      f.push_back({s.name,
                   "motion model '" + e.name + "' has no parameter '" + s.name + "'" +
                       did_you_mean(s.name, names),
                   true});
      continue;
    }
    for (size_t j = 0; j < i; ++j) {
      if (in.settings[j].name == s.name)
        f.push_back({s.name, "parameter '" + s.name + "' is set twice", true});
    }
    try {
      const RangeCheck r = apply_range(*d, s.value);
      if (r.report) f.push_back({s.name, *r.report, false});
    } catch (const Error& e) {
      f.push_back({s.name, e.what(), true});
    }
  }
}

}  // namespace

const char* value_source_name(ValueSource source) {
  switch (source) {
    case ValueSource::kExplicit:
      return "explicit";
    case ValueSource::kStyle:
      return "style";
    case ValueSource::kModel:
      return "model";
  }
  return "model";
}

void MotionModel::validate_model(const ActionInputs&, std::vector<Finding>&) const {}

std::vector<Finding> MotionModel::validate(const ActionInputs& in) const {
  std::vector<Finding> f;
  check_inputs(in, entry(), f);
  check_settings(in, entry(), f);
  for (const Finding& x : f) {
    if (x.error) return f;  // the model's own checks assume well-formed inputs
  }
  validate_model(in, f);
  return f;
}

std::vector<BoundParameter> MotionModel::bind(const ActionInputs& in) const {
  std::vector<BoundParameter> out;
  for (const ParameterDecl& d : entry().parameters) {
    BoundParameter b;
    b.name = d.name;
    const ParameterSetting* set = nullptr;
    for (const ParameterSetting& s : in.settings) {
      if (s.name == d.name) set = &s;
    }
    if (set) {
      b.value = set->value;
      b.source = ValueSource::kExplicit;
    } else if (const ParameterDefault* def = in.style->find_default(d.name)) {
      b.value = value_from_default(d, *def);
      b.source = ValueSource::kStyle;
    } else {
      b.value = model_default(d, in);
      b.source = ValueSource::kModel;
    }
    RangeCheck r = apply_range(d, b.value);
    b.value = r.value;
    b.report = r.report;
    out.push_back(std::move(b));
  }
  return out;
}

MotionModelOutput MotionModel::execute(const ActionInputs& in) const {
  const std::vector<Finding> findings = validate(in);
  std::string errors;
  for (const Finding& f : findings) {
    if (f.error) errors += (errors.empty() ? "" : "; ") + f.message;
  }
  if (!errors.empty()) throw Error(entry().name + ": " + errors);
  std::vector<BoundParameter> parameters = bind(in);
  MotionModelOutput out = run(in, parameters);
  for (const BoundParameter& b : parameters) {
    if (b.report) out.reports.insert(out.reports.begin(), *b.report);
  }
  out.parameters = std::move(parameters);
  return out;
}

const BoundParameter& bound(std::span<const BoundParameter> parameters, std::string_view name) {
  for (const BoundParameter& b : parameters) {
    if (b.name == name) return b;
  }
  throw Error("no bound parameter '" + std::string(name) + "'");
}

const MotionModelEntry& motion_model_entry(std::string_view name) {
  if (const MotionModelEntry* e = find_motion_model(name)) return *e;
  std::vector<std::string> names;
  for (const MotionModelEntry& e : motion_models()) names.push_back(e.name);
  throw Error("unknown motion model '" + std::string(name) + "'" + did_you_mean(name, names));
}

const MotionModelEntry* find_motion_model(std::string_view name) {
  for (const MotionModelEntry& e : motion_models()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

void register_style_requirements() {
  for (const MotionModelEntry& e : motion_models()) {
    register_motion_model_requirements(e.requirements);
  }
}

}  // namespace shaker::motion
