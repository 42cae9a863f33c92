#include "json_reader.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace shaker::render::testing {

namespace {

struct Parser {
  const std::string& s;
  size_t i = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON at offset " + std::to_string(i) + ": " + what);
  }
  void space() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\t' || s[i] == '\r')) ++i;
  }
  bool eat(char c) {
    space();
    if (i < s.size() && s[i] == c) return ++i, true;
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  bool word(const char* w) {
    const size_t n = std::char_traits<char>::length(w);
    if (s.compare(i, n, w) != 0) return false;
    i += n;
    return true;
  }
  std::string text() {
    expect('"');
    std::string out;
    while (i < s.size() && s[i] != '"') {
      char c = s[i++];
      if (c == '\\') {
        if (i >= s.size()) fail("unfinished escape");
        c = s[i++];
        if (c == 'u') {
          if (i + 4 > s.size()) fail("short \\u escape");
          out += char(std::strtol(s.substr(i, 4).c_str(), nullptr, 16));
          i += 4;
          continue;
        }
        c = c == 'n'   ? '\n'
            : c == 't' ? '\t'
            : c == 'r' ? '\r'
            : c == 'b' ? '\b'
            : c == 'f' ? '\f'
                       : c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        fail("control character in a string");
      }
      out += c;
    }
    if (i >= s.size()) fail("unterminated string");
    ++i;
    return out;
  }
  Json value() {
    space();
    Json v;
    if (i >= s.size()) fail("expected a value");
    const char c = s[i];
    if (c == '{') {
      v.type = Json::Type::kObject;
      ++i;
      if (eat('}')) return v;
      do {
        space();
        const std::string key = text();
        expect(':');
        if (v.object.count(key)) fail("duplicate key '" + key + "'");
        v.object[key] = value();
      } while (eat(','));
      expect('}');
    } else if (c == '[') {
      v.type = Json::Type::kArray;
      ++i;
      if (eat(']')) return v;
      do v.array.push_back(value());
      while (eat(','));
      expect(']');
    } else if (c == '"') {
      v.type = Json::Type::kString;
      v.string = text();
    } else if (word("true") || word("false")) {
      v.type = Json::Type::kBool;
      v.boolean = s[i - 1] == 'e' && s[i - 2] == 'u';
    } else if (word("null")) {
    } else {
      char* end = nullptr;
      v.type = Json::Type::kNumber;
      v.number = std::strtod(s.c_str() + i, &end);
      if (end == s.c_str() + i) fail("expected a value");
      i = size_t(end - s.c_str());
    }
    return v;
  }
};

}  // namespace

const Json& Json::operator[](const std::string& key) const {
  if (type != Type::kObject) throw std::runtime_error("not an object (looking for '" + key + "')");
  const auto it = object.find(key);
  if (it == object.end()) throw std::runtime_error("no key '" + key + "'");
  return it->second;
}

const Json& Json::operator[](size_t i) const {
  if (type != Type::kArray || i >= array.size())
    throw std::runtime_error("no element " + std::to_string(i));
  return array[i];
}

Json parse_json(const std::string& text) {
  Parser p{text};
  Json v = p.value();
  p.space();
  if (p.i != text.size()) p.fail("text after the value");
  return v;
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_json(ss.str());
}

}  // namespace shaker::render::testing
