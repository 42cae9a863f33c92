// Reads style files (docs/style-format.md). Parsing checks the syntax and then every generic rule
// of validate_style (bodyparts, joint limits, ordering, duplicates), and throws the first problem
// in file order as a shaker::Error "file:line:column: expected X, found Y[, did you mean 'Z'?]".
// Any byte sequence is safe input: sizes are bounded (style_lexer.h) and nothing is allocated
// from a number read in the file.
#pragma once

#include <string>
#include <string_view>

#include "skeleton/character_model.h"
#include "style/style.h"
#include "style/style_locations.h"

namespace shaker {

struct ParsedStyle {
  Style style;
  StyleLocations where;
};

// `file` names the text in messages. The style must be for `model`'s character class.
ParsedStyle parse_style_located(std::string_view text, const std::string& file,
                                const CharacterModel& model);
Style parse_style(std::string_view text, const std::string& file, const CharacterModel& model);

// Reads and parses a .style file; a missing or unreadable file is a shaker::Error too.
ParsedStyle load_style_located(const std::string& path, const CharacterModel& model);
Style load_style(const std::string& path, const CharacterModel& model);

// Syntax only, without the rules of validate_style (for tools that want every finding).
ParsedStyle parse_style_syntax(std::string_view text, const std::string& file,
                               const CharacterModel& model);

}  // namespace shaker
