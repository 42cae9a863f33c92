#include "scene/scene_text.h"

#include "core/error.h"

namespace shaker::scene {

namespace {

enum class State { kCode, kComment, kBasic, kLiteral, kMultiBasic, kMultiLiteral };

bool starts(std::string_view text, size_t i, std::string_view s) {
  return text.substr(i, s.size()) == s;
}

// The state after the byte (or bytes) at i, and how many bytes that was.
size_t step(std::string_view t, size_t i, State& s) {
  switch (s) {
    case State::kCode:
      if (t[i] == '#') s = State::kComment;
      if (starts(t, i, "\"\"\"")) return s = State::kMultiBasic, 3;
      if (starts(t, i, "'''")) return s = State::kMultiLiteral, 3;
      if (t[i] == '"') s = State::kBasic;
      if (t[i] == '\'') s = State::kLiteral;
      return 1;
    case State::kComment:
      if (t[i] == '\n') s = State::kCode;
      return 1;
    case State::kBasic:
      if (t[i] == '\\') return 2;
      if (t[i] == '"' || t[i] == '\n') s = State::kCode;
      return 1;
    case State::kLiteral:
      if (t[i] == '\'' || t[i] == '\n') s = State::kCode;
      return 1;
    case State::kMultiBasic:
      if (t[i] == '\\') return 2;
      if (starts(t, i, "\"\"\"")) return s = State::kCode, 3;
      return 1;
    case State::kMultiLiteral:
      if (starts(t, i, "'''")) return s = State::kCode, 3;
      return 1;
  }
  return 1;
}

}  // namespace

void check_scene_text(std::string_view text, const std::string& source) {
  State s = State::kCode;
  int line = 1, column = 1;
  for (size_t i = 0; i < text.size();) {
    if (s == State::kCode && static_cast<unsigned char>(text[i]) >= 0x80) {
      throw Error(SourceLocation{source, line, column},
                  "a non-ASCII character outside a comment or a string (scene files are ASCII "
                  "but for comments and strings)");
    }
    const size_t n = step(text, i, s);
    for (size_t k = i; k < i + n && k < text.size(); ++k) {
      if (text[k] == '\n') {
        ++line;
        column = 1;
      } else if ((static_cast<unsigned char>(text[k]) & 0xC0) != 0x80) {
        ++column;  // columns count characters, as toml++'s do
      }
    }
    i += n;
  }
}

}  // namespace shaker::scene
