// Splits style-file text into lines of whitespace-separated tokens, dropping `#` comments and
// blank lines, and enforcing the size limits that keep parsing bounded on any byte sequence.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shaker {

struct StyleToken {
  std::string_view text;  // a view into the parsed text
  int column = 0;         // 1-based byte column
};

struct StyleLine {
  int number = 0;  // 1-based line number
  std::vector<StyleToken> tokens;
  int end_column = 0;  // the column just past the last token
};

inline constexpr size_t kMaxStyleBytes = 64u << 20;  // a whole file
inline constexpr size_t kMaxStyleLineBytes = 1u << 20;
inline constexpr size_t kMaxStyleTokensPerLine = 4096;

// Throws shaker::Error (file:line:column) when a limit is exceeded. The lines view `text`,
// which must outlive them.
std::vector<StyleLine> tokenize_style(std::string_view text, const std::string& file);

// How a message shows a token: quoted, control and non-ASCII bytes escaped, long tokens cut.
std::string describe_token(std::string_view token);

}  // namespace shaker
