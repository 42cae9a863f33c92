#include "motion/style_library.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "ik/key_goals.h"
#include "style/style_parser.h"

namespace shaker::motion {

namespace fs = std::filesystem;

PreparedStylePtr load_prepared_style(const std::string& path, const MotionModelEntry& entry,
                                     const CharacterModel& model) {
  ParsedStyle parsed = load_style_located(path, model);
  std::vector<Error> errors =
      validate_style(parsed.style, model, &entry.requirements, &parsed.where);
  if (!errors.empty()) throw errors.front();
  if (parsed.style.motion_model != entry.name) {
    throw Error(parsed.where.motion_model, "expected a style of motion model '" + entry.name +
                                               "', found one of '" + parsed.style.motion_model +
                                               "'");
  }
  // Key goals are solved once, here, so every execution reads plain joint values.
  Style resolved = ik::resolve_key_goals(parsed.style, model, &parsed.where);
  return std::make_shared<const PreparedStyle>(std::move(resolved), model, path, entry.requirements,
                                               entry.align_key_time);
}

StyleLibrary::StyleLibrary(std::string root, const CharacterModel& model)
    : root_(std::move(root)), model_(&model) {}

std::vector<std::string> StyleLibrary::style_names(const std::string& motion_model) const {
  std::vector<std::string> names;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(root_) / motion_model, ec)) {
    if (e.path().extension() == ".style") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

PreparedStylePtr StyleLibrary::load(const MotionModelEntry& entry, const std::string& style) {
  std::string path = style;
  if (style.find('/') == std::string::npos) {
    path = (fs::path(root_) / entry.name / (style + ".style")).string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      throw Error("motion model '" + entry.name + "' has no style '" + style + "' (in " +
                  (fs::path(root_) / entry.name).string() + ")" +
                  did_you_mean(style, style_names(entry.name)));
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = cache_.find(path);
  if (it != cache_.end()) return it->second;
  PreparedStylePtr p = load_prepared_style(path, entry, *model_);
  cache_.emplace(path, p);
  return p;
}

}  // namespace shaker::motion
