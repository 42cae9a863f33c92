#include "io/bvh.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace shaker {

const char* bvh_channel_name(BvhChannel c) {
  static const char* const kNames[] = {"Xposition", "Yposition", "Zposition",
                                       "Xrotation", "Yrotation", "Zrotation"};
  return kNames[int(c)];
}

int BvhMotion::find_joint(std::string_view name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (!joints[i].end_site && joints[i].name == name) return int(i);
  }
  return -1;
}

std::vector<std::string> BvhMotion::joint_names() const {
  std::vector<std::string> n;
  for (const BvhJoint& j : joints) {
    if (!j.end_site) n.push_back(j.name);
  }
  return n;
}

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

struct Token {
  std::string_view text;
  int line = 0;
  int column = 0;
};

// Splits the text into whitespace-separated tokens, tracking where each starts. Braces are
// tokens of their own even when glued to a word ("{OFFSET").
class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  // The next token; empty text at the end of the input.
  Token next() {
    skip_space();
    Token t{{}, line_, column()};
    if (pos_ >= text_.size()) return t;
    const size_t start = pos_;
    if (text_[pos_] == '{' || text_[pos_] == '}') {
      ++pos_;
    } else {
      while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '{' &&
             text_[pos_] != '}')
        ++pos_;
    }
    t.text = text_.substr(start, pos_ - start);
    if (pos_ - line_start_ > kBvhMaxLineBytes) line_too_long();
    return t;
  }

  // The rest of the current line (without its line end), then moves to the next line. A line
  // ends at LF, CRLF or a lone CR (old Mac files, and mixtures of all three).
  Token rest_of_line() {
    Token t{{}, line_, column()};
    const size_t start = pos_;
    // memchr-fast: the LF first, then a CR before it (rare but for CRLF's own).
    const size_t lf = std::min(text_.find('\n', pos_), text_.size());
    const void* cr = std::memchr(text_.data() + start, '\r', lf - start);
    size_t end = lf;
    pos_ = lf;
    if (cr) {
      end = size_t(static_cast<const char*>(cr) - text_.data());
      if (end + 1 < lf) pos_ = end;  // a lone CR ends the line; CRLF ends at the LF
    }
    if (end - line_start_ > kBvhMaxLineBytes) line_too_long();
    t.text = text_.substr(start, end - start);
    if (pos_ < text_.size()) advance_line();
    return t;
  }

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  SourceLocation where(const Token& t) const { return {source_, t.line, t.column}; }
  const std::string& source() const { return source_; }
  size_t size() const { return text_.size(); }

 private:
  // Every line is bounded, so that no token, and no message about one, grows with the file.
  [[noreturn]] void line_too_long() const {
    size_t end = line_start_;
    while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
    throw Error(SourceLocation{source_, line_, 1},
                "expected a line of at most " + std::to_string(kBvhMaxLineBytes) +
                    " bytes, found " + std::to_string(end - line_start_));
  }
  void advance_line() {
    if (pos_ - line_start_ > kBvhMaxLineBytes) line_too_long();
    ++pos_;
    ++line_;
    line_start_ = pos_;
  }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n' ||
          (text_[pos_] == '\r' && (pos_ + 1 >= text_.size() || text_[pos_ + 1] != '\n'))) {
        advance_line();  // LF, or a lone CR (CRLF's CR is skipped, its LF breaks the line)
      } else {
        ++pos_;
      }
    }
    if (pos_ - line_start_ > kBvhMaxLineBytes) line_too_long();  // trailing blanks
  }
  int column() const { return int(pos_ - line_start_) + 1; }

  std::string_view text_;
  const std::string& source_;
  size_t pos_ = 0;
  size_t line_start_ = 0;
  int line_ = 1;
};

std::string quoted(std::string_view s) {
  return s.empty() ? "the end of the file" : describe_token(s);
}

// Decimal numbers as BVH writers produce them ("0", "-0.0000", ".0083333", "1e-5"), finite and
// no larger than kBvhMaxMagnitude.
// Plain decimals ("-12.3456", what every BVH writer emits) without from_chars: a mantissa
// below 2^53 over a power of ten up to 1e22 are both exact, so their quotient is the correctly
// rounded value from_chars would give (Clinger's fast path). Anything else takes from_chars.
// The length of the plain decimal at the start of s, its value in v; 0 when s does not start
// with one the fast path can take exactly.
size_t plain_decimal_prefix(std::string_view s, double& v) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  size_t i = 0;
  const bool negative = !s.empty() && s[0] == '-';
  if (negative) ++i;
  uint64_t m = 0;
  int digits = 0, fraction = -1;  // fraction: digits after the point, -1 before it
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '.' && fraction < 0) {
      fraction = 0;
      continue;
    }
    if (c < '0' || c > '9') break;
    if (digits >= 18) return 0;
    m = m * 10 + uint64_t(c - '0');
    ++digits;
    if (fraction >= 0) ++fraction;
  }
  if (digits == 0 || m >= (uint64_t(1) << 53) || fraction > 22) return 0;
  const double x = double(m) / kPow10[fraction < 0 ? 0 : fraction];
  v = negative ? -x : x;
  return i;
}

bool parse_number(std::string_view s, double& v) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  if (plain_decimal_prefix(s, v) == s.size()) return std::abs(v) <= kBvhMaxMagnitude;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::abs(v) <= kBvhMaxMagnitude;
}

// What to say about a token parse_number refused.
std::string expected_number(std::string_view s) {
  double v = 0.0;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (!s.empty() && r.ptr == s.data() + s.size() &&
      (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && !(std::abs(v) <= 1.0))))
    return "expected a finite number of magnitude at most 1e9";
  return "expected a number";
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : lex_(text, source) {}

  BvhMotion parse() {
    m_.source = lex_.source();
    expect_word("HIERARCHY");
    const Token root = lex_.next();
    if (root.text != "ROOT") fail(root, "expected 'ROOT' after HIERARCHY");
    parse_joint(-1, false, 0);
    motion();
    return std::move(m_);
  }

 private:
  [[noreturn]] void fail(const Token& t, const std::string& what) {
    throw Error(lex_.where(t), what + ", found " + quoted(t.text));
  }
  Token expect_word(std::string_view word) {
    const Token t = lex_.next();
    if (t.text != word) fail(t, "expected '" + std::string(word) + "'");
    return t;
  }
  double number(const char* what) {
    const Token t = lex_.next();
    double v = 0.0;
    if (!parse_number(t.text, v)) fail(t, expected_number(t.text) + " (" + what + ")");
    return v;
  }

  void parse_joint(int parent, bool end_site, int depth) {
    if (depth >= kBvhMaxDepth)
      throw Error(lex_.where(lex_.next()),
                  "hierarchy nested deeper than " + std::to_string(kBvhMaxDepth) + " joints");
    if (int(m_.joints.size()) >= kBvhMaxJoints)
      throw Error(lex_.where(lex_.next()),
                  "more than " + std::to_string(kBvhMaxJoints) + " joints in the hierarchy");
    BvhJoint j;
    j.parent = parent;
    j.end_site = end_site;
    const Token name = lex_.next();
    j.line = name.line;
    if (end_site) {
      if (name.text != "Site") fail(name, "expected 'Site' after 'End'");
      j.name = m_.joints[parent].name + "_End";
    } else {
      if (name.text.empty() || name.text == "{" || name.text == "}")
        fail(name, "expected a joint name");
      j.name = std::string(name.text);
      if (m_.find_joint(j.name) >= 0) fail(name, "duplicate joint name");
    }
    expect_word("{");
    expect_word("OFFSET");
    j.offset.x = number("OFFSET x");
    j.offset.y = number("OFFSET y");
    j.offset.z = number("OFFSET z");
    if (!end_site) channels(j);
    const int index = int(m_.joints.size());
    m_.joints.push_back(std::move(j));
    for (;;) {
      const Token t = lex_.next();
      if (t.text == "}") return;
      if (end_site) fail(t, "expected '}' closing the End Site");
      if (t.text == "JOINT") {
        parse_joint(index, false, depth + 1);
      } else if (t.text == "End") {
        parse_joint(index, true, depth + 1);
      } else {
        fail(t, "expected 'JOINT', 'End Site' or '}' in joint " +
                    describe_token(m_.joints[index].name));
      }
    }
  }

  void channels(BvhJoint& j) {
    expect_word("CHANNELS");
    const Token count = lex_.next();
    double n = 0.0;
    if (!parse_number(count.text, n) || n != std::floor(n) || n < 0 || n > 6)
      fail(count, "expected a channel count from 0 to 6");
    static const std::vector<std::string> kNames = {"Xposition", "Yposition", "Zposition",
                                                    "Xrotation", "Yrotation", "Zrotation"};
    bool seen[6] = {};
    for (int i = 0; i < int(n); ++i) {
      const Token t = lex_.next();
      int c = -1;
      for (int k = 0; k < 6; ++k) {
        if (t.text == kNames[k]) c = k;
      }
      if (c < 0) fail(t, "expected a channel name" + did_you_mean(t.text, kNames));
      if (seen[c]) fail(t, "channel listed twice in joint " + describe_token(j.name));
      seen[c] = true;
      j.channels.push_back(BvhChannel(c));
    }
    j.first_channel = m_.channel_count;
    m_.channel_count += int(n);
  }

  void motion() {
    expect_word("MOTION");
    const Token frames = expect_word("Frames:");
    const Token count = lex_.next();
    double n = 0.0;
    const auto r = std::from_chars(count.text.data(), count.text.data() + count.text.size(), n);
    if (r.ec != std::errc() || r.ptr != count.text.data() + count.text.size() ||
        n != std::floor(n) || n < 1)
      fail(count, "expected a positive whole frame count after 'Frames:'");
    if (n * std::max(1, m_.channel_count) > double(kBvhMaxValues))
      fail(count,
           "absurd frame count (more than " + std::to_string(kBvhMaxValues) + " values in all)");
    m_.frame_count = int(n);
    expect_word("Frame");
    expect_word("Time:");
    const Token ft = lex_.next();
    if (!parse_number(ft.text, m_.frame_time) || m_.frame_time <= 0.0 || m_.frame_time > 60.0)
      fail(ft, "expected a frame time in seconds (0 < t <= 60) after 'Frame Time:'");
    lex_.rest_of_line();  // whatever follows the frame time on its line must be blank
    frames_lines(frames);
  }

  void frames_lines(const Token& frames_token) {
    const int c = m_.channel_count;
    // Reserve no more than the text could hold (every value takes at least two bytes, a digit and
    // a separator), so a lying frame count cannot exhaust memory and an honest one never
    // reallocates: the values cost at most 4 bytes per input byte (docs/input-limits.md).
    m_.values.reserve(size_t(std::min<long long>(1LL * m_.frame_count * c, lex_.size() / 2 + 1)));
    int f = 0;
    while (f < m_.frame_count) {
      if (lex_.at_end())
        throw Error(lex_.where(lex_.next()),
                    "the header (line " + std::to_string(frames_token.line) + ") promises " +
                        std::to_string(m_.frame_count) + " frames, the file ends after " +
                        std::to_string(f));
      const Token line = lex_.rest_of_line();
      std::string_view s = line.text;
      size_t p = 0;
      int k = 0;
      while (p < s.size()) {
        while (p < s.size() && is_space(s[p])) ++p;
        if (p >= s.size()) break;
        const size_t start = p;
        double x = 0.0;
        // Most values are plain decimals, read in the same pass that finds their end.
        const size_t used = plain_decimal_prefix(s.substr(start), x);
        const bool plain = used > 0 && (start + used == s.size() || is_space(s[start + used])) &&
                           std::abs(x) <= kBvhMaxMagnitude;
        if (plain) {
          p = start + used;
        } else {
          while (p < s.size() && !is_space(s[p])) ++p;
        }
        auto token = [&] {
          return Token{s.substr(start, p - start), line.line, line.column + int(start)};
        };
        if (!plain && !parse_number(token().text, x))
          fail(token(), expected_number(token().text) + " in frame " + std::to_string(f));
        if (k >= c)
          fail(token(), "frame " + std::to_string(f) + " has more values than the " +
                            std::to_string(c) + " channels of the hierarchy");
        m_.values.push_back(x);
        ++k;
      }
      if (k == 0) continue;  // a blank line between frames
      if (k < c)
        throw Error(SourceLocation{lex_.source(), line.line, 0},
                    "frame " + std::to_string(f) + " has " + std::to_string(k) +
                        " values, the hierarchy declares " + std::to_string(c) + " channels");
      ++f;
    }
    if (!lex_.at_end()) {
      const Token t = lex_.next();
      fail(t, "expected the end of the file after " + std::to_string(m_.frame_count) +
                  " frames (the header's 'Frames:' count)");
    }
  }

  Lexer lex_;
  BvhMotion m_;
};

}  // namespace

BvhMotion parse_bvh(std::string_view text, const std::string& source) {
  return Parser(text, source).parse();
}

BvhMotion read_bvh_file(const std::string& path) {
  return parse_bvh(read_text_file(path, "BVH", kMaxBvhBytes), path);
}

Quat bvh_local_rotation(const BvhMotion& m, int joint, int frame) {
  static const Vec3 kAxes[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const BvhJoint& j = m.joints[joint];
  const double* v = m.frame(frame) + j.first_channel;
  Quat q = identity_quat();
  for (size_t i = 0; i < j.channels.size(); ++i) {
    const int c = int(j.channels[i]);
    if (c >= 3) q = q * axis_angle(kAxes[c - 3], v[i] * kDegToRad);
  }
  return q;
}

Vec3 bvh_local_translation(const BvhMotion& m, int joint, int frame) {
  const BvhJoint& j = m.joints[joint];
  Vec3 p = j.offset;
  if (j.channels.empty()) return p;
  const double* v = m.frame(frame) + j.first_channel;
  for (size_t i = 0; i < j.channels.size(); ++i) {
    const int c = int(j.channels[i]);
    if (c < 3) p[c] += v[i];
  }
  return p;
}

std::vector<Vec3> bvh_rest_positions(const BvhMotion& m) {
  std::vector<Vec3> p(m.joints.size());
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const BvhJoint& j = m.joints[i];
    p[i] = j.parent < 0 ? j.offset : p[j.parent] + j.offset;
  }
  return p;
}

}  // namespace shaker
