#include "style/style_syntax.h"

#include <charconv>
#include <cmath>

namespace shaker::style_syntax {

Cursor::Cursor(std::string_view text, std::string file, const CharacterModel& model)
    : lines_(text, file), file_(std::move(file)), model_(&model) {}

size_t Cursor::lines_before_end() const { return lines_.lines_before("end"); }

SourceLocation Cursor::at(const StyleLine& l, size_t i) const {
  return {file_, l.number, i < l.tokens.size() ? l.column(i) : l.end_column};
}

SourceLocation Cursor::end_of_file() const { return {file_, lines_.last_line() + 1, 1}; }

void Cursor::expected(const StyleLine& l, size_t i, const std::string& what,
                      const std::string& suffix) const {
  const std::string found =
      i < l.tokens.size() ? describe_token(l.tokens[i].text) : std::string("end of line");
  throw Error(at(l, i), "expected " + what + ", found " + found + suffix);
}

void Cursor::expected_at_end_of_file(const std::string& what) const {
  throw Error(end_of_file(), "expected " + what + ", found end of file");
}

bool Cursor::looks_like_number(std::string_view t) {
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
  if (t.empty()) return false;
  if ((t[0] >= '0' && t[0] <= '9') || t[0] == '.') return true;
  // Spelled-out non-finite values are numbers too, so that they are reported as such.
  std::string lower;
  for (char ch : t.substr(0, 8)) lower += char(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
  return lower == "nan" || lower == "inf" || lower == "infinity";
}

const char* Cursor::read_number(const StyleLine& l, size_t i, double& v) const {
  if (i >= l.tokens.size()) return "";
  std::string_view t = l.tokens[i].text;
  if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec == std::errc::result_out_of_range) return " (a finite number)";
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) return " (a number)";
  if (!std::isfinite(v)) return " (a finite number)";
  if (std::fabs(v) > kMaxMagnitude) return " (a number within +-1e9)";
  return nullptr;
}

std::optional<double> Cursor::number_or_none(const StyleLine& l, size_t i,
                                             const std::string& what) const {
  if (i < l.tokens.size() && l.tokens[i].text == "none") return std::nullopt;
  if (i < l.tokens.size() && !looks_like_number(l.tokens[i].text)) {
    expected(l, i, what + " (seconds or 'none')");
  }
  return number(l, i, [&] { return what + " (seconds or 'none')"; });
}

std::string Cursor::name(const StyleLine& l, size_t i, std::string_view what) const {
  if (i >= l.tokens.size()) expected(l, i, std::string(what));
  const std::string_view t = l.tokens[i].text;
  bool ok = !t.empty() && t.size() <= kMaxNameLength &&
            ((t[0] >= 'a' && t[0] <= 'z') || (t[0] >= 'A' && t[0] <= 'Z'));
  for (char c : t) {
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                c == '-' || c == '_');
  }
  if (!ok) expected(l, i, std::string(what) + " (a letter, then letters, digits, '-' or '_')");
  return std::string(t);
}

int Cursor::bodypart(const StyleLine& l, size_t i) const {
  if (i >= l.tokens.size()) expected(l, i, "a bodypart name");
  const int b = model_->find_bodypart(l.tokens[i].text);
  if (b < 0) {
    expected(l, i, "a bodypart name", did_you_mean(l.tokens[i].text, model_->bodypart_names()));
  }
  return b;
}

void Cursor::unknown_keyword(const StyleLine& l, size_t i, const std::vector<std::string>& words,
                             const char* what) const {
  std::string list;
  for (const std::string& w : words) list += (list.empty() ? "" : ", ") + w;
  expected(l, i, std::string(what) + " (" + list + ")",
           i < l.tokens.size() ? did_you_mean(l.tokens[i].text, words) : std::string());
}

BodyPoint Cursor::body_point(const StyleLine& l, size_t& i) const {
  BodyPoint p;
  if (i < l.tokens.size() && l.tokens[i].text.find('.') != std::string_view::npos) {
    const int h = model_->find_handle(l.tokens[i].text);
    if (h < 0) {
      std::vector<std::string> names;
      for (const Handle& hd : model_->handles()) names.push_back(hd.name);
      expected(l, i, "a handle name", did_you_mean(l.tokens[i].text, names));
    }
    const Handle& hd = model_->handles()[h];
    p.handle = hd.name;
    p.bodypart = hd.bodypart;
    p.point = hd.point;
    ++i;
    return p;
  }
  if (i >= l.tokens.size()) expected(l, i, "a handle name or a bodypart name and a point");
  p.bodypart = bodypart(l, i);
  const std::string part(l.tokens[i].text);
  p.point = vec3(l, i + 1, "a point in " + part + "'s frame");
  i += 4;
  return p;
}

Vec3 Cursor::vec3(const StyleLine& l, size_t i, const std::string& what) const {
  static const char* const kAxis[] = {"x", "y", "z"};
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = number(l, i + k, std::string(kAxis[k]) + " of " + what);
  return v;
}

}  // namespace shaker::style_syntax
