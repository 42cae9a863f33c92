// Internal to the style parser: a cursor over tokenized lines with the token readers every block
// shares, each throwing "file:line:column: expected X, found Y".
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.h"
#include "skeleton/character_model.h"
#include "style/style.h"
#include "style/style_keywords.h"
#include "style/style_lexer.h"
#include "style/style_locations.h"

namespace shaker::style_syntax {

// Bounds on what a style may hold; generous for real styles, small enough that no input can
// make the parser work or allocate absurdly.
inline constexpr double kMaxMagnitude = 1e9;
inline constexpr size_t kMaxNameLength = 64;

class Cursor {
 public:
  Cursor(std::string_view text, std::string file, const CharacterModel& model);

  bool at_end() const { return lines_.at_end(); }
  // Read as `const StyleLine& l = c.next();`: the line lives as long as the reference.
  StyleLine next() { return lines_.next(); }
  // The lines from here to the next `end` line (or the end of the file): what a block's vectors
  // reserve, so that a block of 10^6 lines does not grow them by doubling.
  size_t lines_before_end() const;
  const CharacterModel& model() const { return *model_; }
  const std::string& file() const { return file_; }

  // Token i of the line, or just past its end when i is beyond the last token.
  SourceLocation at(const StyleLine& l, size_t i) const;
  SourceLocation line_start(const StyleLine& l) const { return {file_, l.number, 1}; }
  SourceLocation end_of_file() const;

  [[noreturn]] void expected(const StyleLine& l, size_t i, const std::string& what,
                             const std::string& suffix = "") const;
  [[noreturn]] void expected_at_end_of_file(const std::string& what) const;

  // The readers below take `what` (or `after`) as a string or as a callable returning one, so
  // that messages are only composed when there is an error to report.

  // Throws unless token i is past the end of the line.
  template <typename What>
  void expect_end(const StyleLine& l, size_t i, const What& after) const {
    if (i < l.tokens.size()) expected(l, i, "end of line after " + describe(after));
  }

  static bool looks_like_number(std::string_view t);
  // A finite number of magnitude <= kMaxMagnitude.
  template <typename What>
  double number(const StyleLine& l, size_t i, const What& what) const {
    double v = 0.0;
    const char* problem = read_number(l, i, v);
    if (problem) expected(l, i, describe(what) + problem);
    return v;
  }
  // A number or the word `none`.
  std::optional<double> number_or_none(const StyleLine& l, size_t i, const std::string& what) const;
  // A letter, then letters, digits, '-' or '_'; at most kMaxNameLength bytes.
  std::string name(const StyleLine& l, size_t i, std::string_view what) const;
  int bodypart(const StyleLine& l, size_t i) const;
  // The row of `table` (rows with a `word`, style_keywords.h) that token i spells; otherwise
  // "expected WHAT (w1, w2, ...)" with a did-you-mean suggestion.
  template <typename Row, size_t N>
  const Row& keyword(const StyleLine& l, size_t i, const Row (&table)[N], const char* what) const {
    if (i < l.tokens.size()) {
      if (const Row* r = find_keyword(table, l.tokens[i].text)) return *r;
    }
    std::vector<std::string> words;
    for (const Row& r : table) words.emplace_back(r.word);
    unknown_keyword(l, i, words, what);
  }
  // A handle name ("L_Hand.palm") or BODYPART x y z; advances i past it.
  BodyPoint body_point(const StyleLine& l, size_t& i) const;
  // Exactly three numbers from token i on.
  Vec3 vec3(const StyleLine& l, size_t i, const std::string& what) const;

 private:
  template <typename What>
  static std::string describe(const What& what) {
    if constexpr (std::is_invocable_v<What>) {
      return what();
    } else {
      return std::string(what);
    }
  }
  [[noreturn]] void unknown_keyword(const StyleLine& l, size_t i,
                                    const std::vector<std::string>& words, const char* what) const;
  // nullptr on success, else what was wrong: " (a number)", " (a finite number)", ...
  const char* read_number(const StyleLine& l, size_t i, double& v) const;

  StyleLineReader lines_;
  std::string file_;
  const CharacterModel* model_;
};

// Where each keyword a block allows once was first given, keyed by the keyword's value.
template <typename K>
class FirstSeen {
 public:
  const SourceLocation* find(K key) const {
    for (const auto& [k, at] : seen_) {
      if (k == key) return &at;
    }
    return nullptr;
  }
  bool has(K key) const { return find(key) != nullptr; }
  // Records line l's keyword (token 0) as `key`; a second one is "expected a single 'WORD'
  // line, found 'WORD' (the first is at line N)".
  void once(const Cursor& c, const StyleLine& l, K key) {
    if (const SourceLocation* first = find(key)) {
      c.expected(l, 0, "a single '" + std::string(l.tokens[0].text) + "' line",
                 " (the first is at line " + std::to_string(first->line) + ")");
    }
    seen_.emplace_back(key, c.at(l, 0));
  }

 private:
  std::vector<std::pair<K, SourceLocation>> seen_;
};

// Block parsers; each is called after its opening line and consumes up to its `end`.
BaseMotion parse_base_motion(Cursor& c, const StyleLine& header, BaseMotionLocations& where);
// A `goal` line inside a key (key_goal_parser.cc).
KeyGoal parse_key_goal(const Cursor& c, const StyleLine& l, KeyGoalLocations& where);

}  // namespace shaker::style_syntax
