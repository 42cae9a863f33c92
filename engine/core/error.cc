#include "core/error.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

namespace shaker {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? "<input>" : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

namespace {

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  // A name longer than any plausible typo gets no suggestion: the distance costs the product of
  // the lengths, and a 10 MB token would take seconds (issue 16).
  if (name.size() > kMaxSuggestedNameBytes) return std::string();
  // Beyond about a third of the word, a suggestion is noise rather than help.
  const size_t limit = std::max<size_t>(2, (name.size() + 2) / 3);
  std::string best;
  size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    // The distance is at least the difference in length: skip what cannot be close.
    if (c.size() > name.size() + limit || name.size() > c.size() + limit) continue;
    const size_t d = edit_distance(name, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best_d <= limit ? best : std::string();
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string best = closest_name(name, candidates);
  return best.empty() ? std::string() : ", did you mean " + describe_token(best) + "?";
}

std::string describe_token(std::string_view token) {
  // The cut counts what is shown, escapes included, so a binary token echoes no more than a
  // plain one (40 bytes of \xNN would be 160 characters).
  std::string s = "'";
  size_t i = 0;
  for (; i < token.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    char shown[8] = {char(c), 0};
    if (c < 0x20 || c >= 0x7f || c == '\'' || c == '\\')
      std::snprintf(shown, sizeof shown, "\\x%02x", c);
    if (s.size() - 1 + std::strlen(shown) > kShownTokenBytes) break;
    s += shown;
  }
  if (i < token.size()) s += "...";
  return s + "'";
}

std::string format_number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}

}  // namespace shaker
