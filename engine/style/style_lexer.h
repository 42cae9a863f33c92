// Splits style-file text into lines of whitespace-separated tokens, dropping `#` comments and
// blank lines, and enforcing the size limits that keep parsing bounded on any byte sequence.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"  // describe_token, for the parser's messages

namespace shaker {

// A view into the parsed text; its column is found from its line's start (StyleLine::column),
// which keeps a token at 16 bytes: a 64 MiB style holds millions of them.
struct StyleToken {
  std::string_view text;
};

struct StyleLine {
  int number = 0;                      // 1-based line number
  int end_column = 0;                  // the column just past the last token
  const char* start = nullptr;         // the line's first byte
  std::span<const StyleToken> tokens;  // into StyleLines::tokens

  // The 1-based byte column of token i.
  int column(size_t i) const { return int(tokens[i].text.data() - start) + 1; }
};

// Every token of a text in one array, each line a span of it: no allocation per line, so that
// the lines of a style cost a fixed number of bytes per token (docs/input-limits.md).
struct StyleLines {
  std::vector<StyleToken> tokens;
  std::vector<StyleLine> lines;
};

inline constexpr size_t kMaxStyleBytes = 64u << 20;  // a whole file
inline constexpr size_t kMaxStyleLineBytes = 1u << 20;
inline constexpr size_t kMaxStyleTokensPerLine = 4096;

// Throws shaker::Error (file:line:column) when a limit is exceeded. The lines view `text`,
// which must outlive them.
StyleLines tokenize_style(std::string_view text, const std::string& file);

}  // namespace shaker
