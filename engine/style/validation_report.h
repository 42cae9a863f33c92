// Internal to the style validator: collects findings with a location when the parser supplied
// one, or with a path naming the element otherwise.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "skeleton/character_model.h"
#include "style/style.h"
#include "style/style_locations.h"

namespace shaker::style_rules {

class Report {
 public:
  explicit Report(std::vector<Error>& out) : out_(&out) {}
  void add(const SourceLocation* where, const std::string& path, const std::string& message) {
    if (where && where->line > 0) {
      out_->emplace_back(*where, message);
    } else {
      out_->emplace_back(path.empty() ? message : path + ": " + message);
    }
  }

 private:
  std::vector<Error>* out_;
};

// Element i of an optional location vector, or nullptr.
template <typename T>
const T* item(const std::vector<T>* v, size_t i) {
  return v && i < v->size() ? &(*v)[i] : nullptr;
}

// A letter, then letters, digits, '-' or '_' (at most 64 bytes): what the parser reads as a name.
bool is_style_name(const std::string& s);

// A number as messages print it (up to 6 significant digits).
std::string show(double v);

// The generic rules of one base motion; `first` is the style's first base motion (whose key-time
// names every other one repeats), nullptr for the first itself.
void check_base_motion(const BaseMotion& b, const BaseMotion* first, const CharacterModel& m,
                       const BaseMotionLocations* where, const std::string& path, Report& r);

// The rules on one key's goals; `where` is that key's goal locations (or nullptr).
void check_key_goals(const PoseKey& key, const CharacterModel& m,
                     const std::vector<KeyGoalLocations>* where, const std::string& path,
                     Report& r);

// The joint-limit rule on one bodypart's values (degrees); returns the message and sets *bad to
// the offending value's index, or returns "" when within limits.
std::string check_joint_values(const CharacterModel& m, int bodypart,
                               const std::vector<double>& dofs, size_t* bad);

}  // namespace shaker::style_rules
