// Internal to the style validator: collects findings with a location when the parser supplied
// one, or with a path naming the element otherwise.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "skeleton/character_model.h"
#include "style/style.h"
#include "style/style_locations.h"
#include "style/style_validator.h"  // kMaxStyleFindings

namespace shaker::style_rules {

// Keeps the first kMaxStyleFindings findings and counts the rest, so that the memory a report
// takes is bounded however many lines of a style are wrong (docs/input-limits.md).
class Report {
 public:
  explicit Report(std::vector<Error>& out) : out_(&out) {}
  void add(const SourceLocation* where, const std::string& path, const std::string& message) {
    if (out_->size() >= kMaxStyleFindings) {
      ++dropped_;
      return;
    }
    if (where && where->line > 0) {
      out_->emplace_back(*where, message);
    } else {
      out_->emplace_back(path.empty() ? message : path + ": " + message);
    }
  }
  size_t dropped() const { return dropped_; }

 private:
  std::vector<Error>* out_;
  size_t dropped_ = 0;
};

// Element i of an optional location vector, or nullptr.
template <typename T>
const T* item(const std::vector<T>* v, size_t i) {
  return v && i < v->size() ? &(*v)[i] : nullptr;
}

// Per item, whether an earlier item has the same name (`name(item)` returns a reference into
// the item). Each name is read once and looked up in a hash table: O(n) for n items, where
// comparing every pair took seconds for 10^5 of them. The table is open-addressed item indices
// (4 bytes a slot, at most half full) beside a view of each name, not a node per name, so that
// its memory stays about 24 bytes per item (docs/input-limits.md).
template <typename Item, typename Name>
std::vector<char> repeated_names(const std::vector<Item>& items, Name&& name) {
  std::vector<char> repeated(items.size(), 0);
  size_t slots = 16;
  while (slots < 2 * items.size()) slots *= 2;
  constexpr uint32_t kEmpty = UINT32_MAX;
  std::vector<uint32_t> table(slots, kEmpty);
  std::vector<std::string_view> names;  // each name read once
  names.reserve(items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string_view n = names.emplace_back(name(items[i]));
    for (size_t h = std::hash<std::string_view>{}(n) & (slots - 1);; h = (h + 1) & (slots - 1)) {
      if (table[h] == kEmpty) {
        table[h] = uint32_t(i);
        break;
      }
      if (names[table[h]] == n) {
        repeated[i] = 1;
        break;
      }
    }
  }
  return repeated;
}

// A letter, then letters, digits, '-' or '_' (at most 64 bytes): what the parser reads as a name.
bool is_style_name(const std::string& s);

// A name as messages quote it: 'NAME' when it is a style name, otherwise cut and escaped as the
// parser shows tokens (style_lexer.h's describe_token), so that no message echoes a huge or
// binary string built in code.
std::string quoted(const std::string& name);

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
