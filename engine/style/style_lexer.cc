#include "style/style_lexer.h"

#include <cstdio>

#include "core/error.h"

namespace shaker {

std::vector<StyleLine> tokenize_style(std::string_view text, const std::string& file) {
  if (text.size() > kMaxStyleBytes) {
    throw Error(SourceLocation{file, 1, 1},
                "expected at most " + std::to_string(kMaxStyleBytes >> 20) +
                    " MiB of style text, found " + std::to_string(text.size()) + " bytes");
  }
  std::vector<StyleLine> lines;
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
    StyleLine line;
    line.number = number;
    size_t i = pos;
    while (i < eol) {
      const char c = text[i];
      if (c == '#') break;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') {
        ++i;
        continue;
      }
      const size_t start = i;
      while (i < eol && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' && text[i] != '\v' &&
             text[i] != '\f' && text[i] != '#') {
        ++i;
      }
      if (line.tokens.size() == kMaxStyleTokensPerLine) {
        throw Error(SourceLocation{file, number, int(start - pos) + 1},
                    "expected at most " + std::to_string(kMaxStyleTokensPerLine) +
                        " values on a line, found more");
      }
      line.tokens.push_back({text.substr(start, i - start), int(start - pos) + 1});
      line.end_column = int(i - pos) + 1;
    }
    if (!line.tokens.empty()) lines.push_back(std::move(line));
    pos = eol + 1;
  }
  return lines;
}

std::string describe_token(std::string_view token) {
  constexpr size_t kShown = 40;
  std::string s = "'";
  for (size_t i = 0; i < token.size() && i < kShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c >= 0x7f || c == '\'' || c == '\\') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      s += buf;
    } else {
      s += char(c);
    }
  }
  if (token.size() > kShown) s += "...";
  return s + "'";
}

}  // namespace shaker
