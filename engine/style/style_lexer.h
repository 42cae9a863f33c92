// Splits style-file text into lines of whitespace-separated tokens, dropping `#` comments and
// blank lines, and enforcing the size limits that keep parsing bounded on any byte sequence.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"  // describe_token, for the parser's messages

namespace shaker {

// A token as its place in its line (lines are at most 1 MiB).
struct StyleToken {
  uint32_t offset = 0;  // from the line's first byte
  uint32_t size = 0;
};

// A line's tokens, read as `tokens[i].text` and `tokens.size()`; they view the text.
class StyleTokens {
 public:
  struct Text {
    std::string_view text;
  };
  StyleTokens() = default;
  StyleTokens(const char* line, std::vector<StyleToken> tokens)
      : line_(line), tokens_(std::move(tokens)) {}
  size_t size() const { return tokens_.size(); }
  Text operator[](size_t i) const { return {{line_ + tokens_[i].offset, tokens_[i].size}}; }
  uint32_t offset(size_t i) const { return tokens_[i].offset; }

 private:
  const char* line_ = nullptr;  // the line's first byte
  std::vector<StyleToken> tokens_;
};

struct StyleLine {
  int number = 0;      // 1-based line number
  int end_column = 0;  // the column just past the last token
  StyleTokens tokens;

  // The 1-based byte column of token i.
  int column(size_t i) const { return int(tokens.offset(i)) + 1; }
};

inline constexpr size_t kMaxStyleBytes = 64u << 20;  // a whole file
inline constexpr size_t kMaxStyleLineBytes = 1u << 20;
inline constexpr size_t kMaxStyleTokensPerLine = 4096;

// Reads the lines that hold tokens one at a time. Construction checks the limits over the whole
// text first, so a limit is reported (shaker::Error, file:line:column) before any syntax, and
// then nothing but the line being read is held: a 64 MiB style's parse keeps no array of its
// tokens (docs/input-limits.md). The lines view `text`, which must outlive them.
class StyleLineReader {
 public:
  StyleLineReader(std::string_view text, const std::string& file);

  bool at_end() const { return pos_ >= text_.size(); }
  StyleLine next();
  // The lines from here to the next one whose first token is `word` (or to the end).
  size_t lines_before(std::string_view word) const;
  // The number of the last line that holds a token (0 when none does).
  int last_line() const { return last_line_; }

 private:
  void skip_empty();

  std::string_view text_;
  size_t pos_ = 0;  // the next line with a token, or text_.size()
  int number_ = 0;  // its number less one
  int last_line_ = 0;
  std::vector<StyleToken> scratch_;  // the line being read
};

}  // namespace shaker
