// Where a motion model's styles come from: `<root>/<motion-model>/<name>.style`, or a path.
// Each style is loaded, validated against its model's requirements, its key goals solved
// (ik/key_goals.h) and prepared (aligned) once,
// then shared: re-executing a model after an edit costs no parsing.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "motion/motion_model.h"
#include "motion/prepared_style.h"

namespace shaker::motion {

class StyleLibrary {
 public:
  StyleLibrary(std::string root, const CharacterModel& model);

  // `style` is a name under the model's folder, or a path when it contains '/'. Throws
  // shaker::Error for a missing style (with the closest name of the model's styles), a file
  // that does not parse or validate (file:line:column), or a style of another motion model.
  PreparedStylePtr load(const MotionModelEntry& model, const std::string& style);

  // The names of the styles shipped for a model, sorted.
  std::vector<std::string> style_names(const std::string& motion_model) const;
  const std::string& root() const { return root_; }

 private:
  std::string root_;
  const CharacterModel* model_;
  std::mutex mutex_;
  std::map<std::string, PreparedStylePtr> cache_;  // by resolved path
};

// Loads and prepares one style file for a model (no cache).
PreparedStylePtr load_prepared_style(const std::string& path, const MotionModelEntry& entry,
                                     const CharacterModel& model);

}  // namespace shaker::motion
