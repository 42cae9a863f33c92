// Errors that carry where bad input came from. Everything below app reports problems by
// throwing shaker::Error; app prints what() and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shaker {

// A place in a text input; line and column count from 1, 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:column", dropping the parts that are unknown.
  std::string str() const;
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(const SourceLocation& where, const std::string& message)
      : std::runtime_error(where.str() + ": " + message), where_(where) {}

  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

// Names longer than this get no suggestion (the edit distance is quadratic in the length).
inline constexpr size_t kMaxSuggestedNameBytes = 64;

// The candidate closest to `name` by edit distance (case-insensitive), or "" when none is
// close enough to be a plausible typo.
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);

// ", did you mean 'X'?" or "" — the suffix every "unknown name" message uses.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

// How a message shows a token from the input (a name, a word, a command-line argument): quoted,
// control and non-ASCII bytes escaped, cut after kShownTokenBytes characters of what it shows
// (escapes included), so that no message echoes a huge or binary input in full.
inline constexpr size_t kShownTokenBytes = 40;
std::string describe_token(std::string_view token);

// A number as error messages print it: up to 9 significant digits, shortest form ("0.5", "1e-12").
std::string format_number(double x);

}  // namespace shaker
