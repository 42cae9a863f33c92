#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "app/data_paths.h"
#include "core/error.h"
#include "ik/key_goals.h"
#include "motion/motion_model.h"
#include "scene/scene_file.h"
#include "skeleton/humanoid.h"
#include "style/style_parser.h"
#include "style/style_validator.h"

namespace shaker::app {

namespace {

size_t goal_count(const Style& s) {
  size_t n = 0;
  for (const BaseMotion& b : s.base_motions) {
    for (const PoseKey& k : b.keys) n += k.goals.size();
  }
  return n;
}

std::string plural(size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

// A scene file loaded as `shaker run` loads it (entities, scripts, parameters, references,
// afters and their cycles), without running it: 1 when it fails.
static int validate_scene(const std::string& path, std::ostream& out, std::ostream& err) {
  try {
    const scene::SceneModel s = scene::load_scene(path, {styles_dir(), {}});
    size_t actions = 0;
    for (const scene::ActorScript& a : s.scripts) actions += a.actions.size();
    out << path << ": ok (" << plural(s.scripts.size(), "actor") << ", "
        << plural(actions, "action") << ")\n";
    return 0;
  } catch (const Error& e) {
    err << e.what() << "\n";
    return 1;
  }
}

// Validates style files: the syntax and generic rules, plus the requirements of the style's
// motion model when that model has registered them; then solves the keys' goals as loading the
// style does, so that a goal the IK cannot meet is reported at its line.
int run_validate(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  if (args.empty())
    throw Error(
        "expected one or more .style or .toml (scene) files (usage: shaker validate FILE...)");
  motion::register_style_requirements();
  int failed = 0;
  for (const std::string& path : args) {
    if (path.ends_with(".toml")) {
      failed += validate_scene(path, out, err);
      continue;
    }
    std::vector<Error> errors;
    size_t base_motions = 0, goals = 0;
    try {
      const ParsedStyle p = load_style_located(path, humanoid());
      base_motions = p.style.base_motions.size();
      goals = goal_count(p.style);
      const auto req = find_motion_model_requirements(p.style.motion_model);
      if (req) errors = validate_style(p.style, humanoid(), &*req, &p.where);
      if (errors.empty() && goals > 0) ik::resolve_key_goals(p.style, humanoid(), &p.where);
    } catch (const Error& e) {
      errors.push_back(e);
    }
    if (errors.empty()) {
      out << path << ": ok (" << plural(base_motions, "base motion")
          << (goals > 0 ? ", " + plural(goals, "goal") + " met" : std::string()) << ")\n";
    } else {
      ++failed;
      for (const Error& e : errors) err << e.what() << "\n";
    }
  }
  return failed ? 1 : 0;
}

}  // namespace shaker::app
