// The tab-separated character table of ../shared/design/humanoid.tsv: one row per bodypart,
// parent before child. Reading it builds a CharacterModel (so any character can be described
// as data); writing prints a model back in the same layout, so the two compare mechanically.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "skeleton/character_model.h"

namespace shaker {

struct CharacterTable {
  std::string preamble;  // the comment lines before the header row, verbatim
  std::vector<Bodypart> bodyparts;
  std::vector<std::string> group_names;
};

// Parses the table text; errors are "source:line:column: ...". Groups are numbered in the order
// of `group_order` when given (every group must be listed), else in order of first appearance.
CharacterTable parse_character_table(std::string_view text, const std::string& source,
                                     const std::vector<std::string>& group_order = {});

// The table of `model` in the humanoid.tsv layout, preceded by `preamble`.
std::string format_character_table(const CharacterModel& model, std::string_view preamble);

}  // namespace shaker
