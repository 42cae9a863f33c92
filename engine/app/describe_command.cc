// `shaker describe MODEL` and `shaker list`: what a motion model declares (parameters with
// their types, units, defaults and ranges; goals with their tolerances; key-times; styles), read
// from the model's table row so that the text cannot drift from the declarations.
#include <ostream>
#include <span>
#include <string>

#include "app/data_paths.h"
#include "core/error.h"
#include "motion/motion_model.h"
#include "motion/style_library.h"
#include "script/layer.h"
#include "script/script.h"
#include "script/tweak.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

std::string tolerance_text(const motion::GoalDecl& g) {
  return g.kind == motion::GoalKind::kPosition ? format_number(g.tolerance * 1000.0) + " mm"
                                               : format_number(g.tolerance * kRadToDeg) + " deg";
}

// The default as the shipped default style gives it (style or model), or why there is none.
std::string default_text(const motion::MotionModelEntry& e, const motion::ParameterDecl& d,
                         motion::StyleLibrary& styles) {
  try {
    const motion::PreparedStylePtr s = styles.load(e, "default");
    const motion::ActionInputs in{&humanoid(), s.get(), {}, {}, nullptr};
    for (const motion::BoundParameter& b : e.factory()->bind(in)) {
      if (b.name == d.name) {
        return motion::format_value(d, b.value) + " (" + motion::value_source_name(b.source) + ")";
      }
    }
  } catch (const Error&) {
  }
  return "-";
}

}  // namespace

int run_describe(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (args.size() != 1) throw Error("usage: shaker describe MODEL (see shaker list)");
  const motion::MotionModelEntry& e = motion::motion_model_entry(args[0]);
  motion::StyleLibrary styles(styles_dir(), humanoid());
  out << "motion model " << e.name << ": " << e.summary << "\n";
  out << "key-times:";
  for (const std::string& k : e.requirements.key_times) out << " " << k;
  out << " (achieve-goal " << e.achieve_goal << ", release-goal " << e.release_goal << ")\n";
  out << "parameters:\n";
  for (const motion::ParameterDecl& d : e.parameters) {
    out << "  " << d.name << "  " << motion::parameter_type_name(d.type)
        << (d.unit.empty() ? "" : " (" + d.unit + ")");
    const std::string range = motion::describe_range(d);
    if (!range.empty())
      out << "  range " << range << ", outside: " << motion::range_policy_name(d.policy);
    out << "  default " << default_text(e, d, styles) << "\n      " << d.summary << "\n";
  }
  out << "goals:\n";
  for (const motion::GoalDecl& g : e.goals) {
    out << "  " << g.name << "  at " << g.key_time << ", within " << tolerance_text(g) << "  "
        << g.summary << "\n";
  }
  out << "transition in: duration " << transition_duration_name(e.transition_duration)
      << ", geometry " << transition_geometry_name(e.transition_geometry) << ", resolve "
      << transition_resolve_name(e.transition_resolve)
      << " unless the style or the script says otherwise (docs/segues.md)\n";
  out << "script parameters:";
  for (const char* r : script::kReservedParameters) out << " " << r;
  out << "\n";
  out << "layered (shaker act ... and " << e.name
      << " ..., a scene's layered = true): groups=GROUP[:replace|blend:W|differential:W],..."
         " (default: all but the root's and the legs'), and a start method:\n";
  for (const std::string& f : script::layer_start_forms()) out << "  " << f << "\n";
  out << "tweaks (shaker act ... tweak=KIND:ACTION:AT[..UNTIL][:TARGET][:FIELD=VALUE...], a "
         "scene's [[actor.tweak]]; the clean-up alone re-runs, docs/scene-format.md):\n";
  for (const script::TweakForm& f : script::tweak_forms())
    out << "  " << f.name << "  " << f.fields << "\n      " << f.meaning << "\n";
  out << "styles:";
  for (const std::string& s : styles.style_names(e.name)) out << " " << s;
  out << "\n";
  return 0;
}

int run_list(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty()) throw Error("usage: shaker list");
  motion::StyleLibrary styles(styles_dir(), humanoid());
  for (const motion::MotionModelEntry& e : motion::motion_models()) {
    out << e.name << ":";
    for (const std::string& s : styles.style_names(e.name)) out << " " << s;
    out << "\n";
  }
  return 0;
}

}  // namespace shaker::app
