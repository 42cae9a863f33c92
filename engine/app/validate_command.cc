#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "motion/motion_model.h"
#include "skeleton/humanoid.h"
#include "style/style_parser.h"
#include "style/style_validator.h"

namespace shaker::app {

// Validates style files: the syntax and generic rules, plus the requirements of the style's
// motion model when that model has registered them.
int run_validate(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  if (args.empty())
    throw Error("expected one or more .style files (usage: shaker validate FILE...)");
  motion::register_style_requirements();
  int failed = 0;
  for (const std::string& path : args) {
    std::vector<Error> errors;
    size_t base_motions = 0;
    try {
      const ParsedStyle p = load_style_located(path, humanoid());
      base_motions = p.style.base_motions.size();
      const auto req = find_motion_model_requirements(p.style.motion_model);
      if (req) errors = validate_style(p.style, humanoid(), &*req, &p.where);
    } catch (const Error& e) {
      errors.push_back(e);
    }
    if (errors.empty()) {
      out << path << ": ok (" << base_motions << " base motion" << (base_motions == 1 ? "" : "s")
          << ")\n";
    } else {
      ++failed;
      for (const Error& e : errors) err << e.what() << "\n";
    }
  }
  return failed ? 1 : 0;
}

}  // namespace shaker::app
