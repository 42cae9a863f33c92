// A small JSON reader for the tests of the ground-truth files (the engine writes JSON and never
// reads it): the whole of JSON's grammar, numbers as doubles, errors thrown as std::runtime_error
// with the offset.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shaker::render::testing {

struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject } type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Json> array;
  std::map<std::string, Json> object;

  // The member `key` of an object; throws when absent or not an object.
  const Json& operator[](const std::string& key) const;
  const Json& operator[](size_t i) const;
  size_t size() const { return type == Type::kArray ? array.size() : object.size(); }
  bool has(const std::string& key) const { return object.count(key) > 0; }
};

Json parse_json(const std::string& text);
Json read_json_file(const std::string& path);

}  // namespace shaker::render::testing
