// Prints a style in the syntax of docs/style-format.md, so that
// parse_style(write_style(s)) == s exactly (numbers are written in their shortest round-trip
// form). Only valid styles are written: the writer runs check_style first and throws its first
// finding, so whatever it prints parses back.
#pragma once

#include <string>
#include <string_view>

#include "skeleton/character_model.h"
#include "style/style.h"

namespace shaker {

// `comment`, when not empty, goes first as `#` lines (one per line of it), then a blank line:
// where the style came from, what its author still has to do. The parser skips it.
std::string write_style(const Style& style, const CharacterModel& model,
                        std::string_view comment = {});

// Writes the style to `path` through a temporary file renamed into place, so a failure never
// leaves a half-written file.
void save_style(const std::string& path, const Style& style, const CharacterModel& model,
                std::string_view comment = {});

}  // namespace shaker
