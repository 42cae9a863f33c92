#include "style/style_lexer.h"

#include <array>

#include "core/error.h"

namespace shaker {

namespace {

enum CharClass : unsigned char { kWord, kBlank, kComment };

// One table look-up per byte: the scan runs twice over up to 64 MiB.
constexpr auto kClasses = [] {
  std::array<CharClass, 256> t{};
  for (unsigned char c : {' ', '\t', '\r', '\v', '\f'}) t[c] = kBlank;
  t['#'] = kComment;
  return t;
}();

CharClass char_class(char c) { return kClasses[static_cast<unsigned char>(c)]; }

// Calls token(start, end) for each token and line_end(number, end_column, tokens, line_start)
// after each line that has one, enforcing the limits. Run twice by tokenize_style: once to count,
// once to fill arrays of exactly that size (growing them by doubling touched twice the memory).
template <typename Token, typename LineEnd>
void scan(std::string_view text, const std::string& file, Token&& token, LineEnd&& line_end) {
  size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    ++number;
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    if (eol - pos > kMaxStyleLineBytes) {
      throw Error(SourceLocation{file, number, 1},
                  "expected a line of at most " + std::to_string(kMaxStyleLineBytes) +
                      " bytes, found " + std::to_string(eol - pos));
    }
    size_t tokens = 0, end_column = 0;
    for (size_t i = pos; i < eol && char_class(text[i]) != kComment;) {
      if (char_class(text[i]) == kBlank) {
        ++i;
        continue;
      }
      const size_t start = i;
      while (i < eol && char_class(text[i]) == kWord) ++i;
      if (tokens == kMaxStyleTokensPerLine) {
        throw Error(SourceLocation{file, number, int(start - pos) + 1},
                    "expected at most " + std::to_string(kMaxStyleTokensPerLine) +
                        " values on a line, found more");
      }
      ++tokens;
      token(start, i);
      end_column = i - pos + 1;
    }
    if (tokens > 0) line_end(number, int(end_column), tokens, pos);
    pos = eol + 1;
  }
}

}  // namespace

StyleLines tokenize_style(std::string_view text, const std::string& file) {
  if (text.size() > kMaxStyleBytes) {
    throw Error(SourceLocation{file, 1, 1},
                "expected at most " + std::to_string(kMaxStyleBytes >> 20) +
                    " MiB of style text, found " + std::to_string(text.size()) + " bytes");
  }
  size_t token_count = 0, line_count = 0;
  scan(
      text, file, [&](size_t, size_t) { ++token_count; },
      [&](int, int, size_t, size_t) { ++line_count; });
  StyleLines out;
  out.tokens.reserve(token_count);
  out.lines.reserve(line_count);
  size_t first = 0;
  scan(
      text, file,
      [&](size_t start, size_t end) { out.tokens.push_back({text.substr(start, end - start)}); },
      [&](int number, int end_column, size_t tokens, size_t line_start) {
        // The array is at its final size: spans into it stay valid.
        out.lines.push_back({number, end_column, text.data() + line_start,
                             std::span(out.tokens).subspan(first, tokens)});
        first += tokens;
      });
  return out;
}

}  // namespace shaker
