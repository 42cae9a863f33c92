#include "style/style_lexer.h"

#include <array>

#include "core/error.h"

namespace shaker {

namespace {

enum CharClass : unsigned char { kWord, kBlank, kComment };

// One table look-up per byte: the text is scanned twice, once to check it, once to read it.
constexpr auto kClasses = [] {
  std::array<CharClass, 256> t{};
  for (unsigned char c : {' ', '\t', '\r', '\v', '\f'}) t[c] = kBlank;
  t['#'] = kComment;
  return t;
}();

CharClass char_class(char c) { return kClasses[static_cast<unsigned char>(c)]; }

size_t line_end(std::string_view text, size_t pos) {
  const size_t eol = text.find('\n', pos);
  return eol == std::string_view::npos ? text.size() : eol;
}

// Calls token(start, end) for each token of the line [pos, eol) until it returns false, and
// returns how many it was called for.
template <typename Token>
size_t scan_line(std::string_view text, size_t pos, size_t eol, Token&& token) {
  size_t tokens = 0;
  for (size_t i = pos; i < eol && char_class(text[i]) != kComment;) {
    if (char_class(text[i]) == kBlank) {
      ++i;
      continue;
    }
    const size_t start = i;
    while (i < eol && char_class(text[i]) == kWord) ++i;
    ++tokens;
    if (!token(start, i)) break;
  }
  return tokens;
}

// Throws at the first line over the limits; returns the number of the last line with a token.
int check_limits(std::string_view text, const std::string& file) {
  if (text.size() > kMaxStyleBytes) {
    throw Error(SourceLocation{file, 1, 1},
                "expected at most " + std::to_string(kMaxStyleBytes >> 20) +
                    " MiB of style text, found " + std::to_string(text.size()) + " bytes");
  }
  int number = 0, last = 0;
  for (size_t pos = 0; pos < text.size();) {
    ++number;
    const size_t eol = line_end(text, pos);
    if (eol - pos > kMaxStyleLineBytes) {
      throw Error(SourceLocation{file, number, 1},
                  "expected a line of at most " + std::to_string(kMaxStyleLineBytes) +
                      " bytes, found " + std::to_string(eol - pos));
    }
    size_t tokens = 0;
    scan_line(text, pos, eol, [&](size_t start, size_t) {
      if (tokens == kMaxStyleTokensPerLine) {
        throw Error(SourceLocation{file, number, int(start - pos) + 1},
                    "expected at most " + std::to_string(kMaxStyleTokensPerLine) +
                        " values on a line, found more");
      }
      ++tokens;
      return true;
    });
    if (tokens > 0) last = number;
    pos = eol + 1;
  }
  return last;
}

}  // namespace

StyleLineReader::StyleLineReader(std::string_view text, const std::string& file)
    : text_(text), last_line_(check_limits(text, file)) {
  skip_empty();
}

void StyleLineReader::skip_empty() {
  while (pos_ < text_.size()) {
    const size_t eol = line_end(text_, pos_);
    if (scan_line(text_, pos_, eol, [](size_t, size_t) { return false; }) > 0) return;
    ++number_;
    pos_ = eol + 1;
  }
  pos_ = text_.size();
}

StyleLine StyleLineReader::next() {
  const size_t eol = line_end(text_, pos_);
  scratch_.clear();
  scan_line(text_, pos_, eol, [&](size_t start, size_t stop) {
    scratch_.push_back({uint32_t(start - pos_), uint32_t(stop - start)});
    return true;
  });
  const StyleToken& last = scratch_.back();
  // One allocation of the exact size, freed with the line.
  StyleLine line{++number_, int(last.offset + last.size) + 1,
                 StyleTokens(text_.data() + pos_, {scratch_.begin(), scratch_.end()})};
  pos_ = eol + 1;
  skip_empty();
  return line;
}

size_t StyleLineReader::lines_before(std::string_view word) const {
  size_t n = 0;
  for (size_t pos = pos_; pos < text_.size();) {
    const size_t eol = line_end(text_, pos);
    std::string_view first;
    const size_t tokens = scan_line(text_, pos, eol, [&](size_t start, size_t stop) {
      first = text_.substr(start, stop - start);
      return false;
    });
    if (tokens > 0) {
      if (first == word) break;
      ++n;
    }
    pos = eol + 1;
  }
  return n;
}

}  // namespace shaker
