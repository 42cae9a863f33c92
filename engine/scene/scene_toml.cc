#include "scene/scene_toml.h"

#include <cmath>
#include <vector>

namespace shaker::scene {

std::string TomlReader::kind(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

double TomlReader::number(const toml::node& n, std::string_view key) const {
  const std::optional<double> v = n.is_number() ? n.value<double>() : std::nullopt;
  if (!v) fail(n, "'" + std::string(key) + "': expected a number, found " + kind(n));
  if (!std::isfinite(*v)) fail(n, "'" + std::string(key) + "': expected a finite number");
  return *v;
}

double TomlReader::number_in(const toml::node& n, std::string_view key, double min, double max,
                             std::string_view unit) const {
  const double v = number(n, key);
  if (v < min || v > max) {
    fail(n, "'" + std::string(key) + "': expected " + format_number(min) + ".." +
                format_number(max) + (unit.empty() ? "" : " " + std::string(unit)) + ", got " +
                format_number(v));
  }
  return v;
}

int TomlReader::integer(const toml::node& n, std::string_view key) const {
  if (!n.is_integer()) fail(n, "'" + std::string(key) + "': expected an integer, found " + kind(n));
  const int64_t v = n.as_integer()->get();
  if (v < -1000000000 || v > 1000000000) fail(n, "'" + std::string(key) + "': out of range");
  return int(v);
}

bool TomlReader::boolean(const toml::node& n, std::string_view key) const {
  if (!n.is_boolean())
    fail(n, "'" + std::string(key) + "': expected true or false, found " + kind(n));
  return n.as_boolean()->get();
}

const std::string& TomlReader::text(const toml::node& n, std::string_view key) const {
  if (!n.is_string()) fail(n, "'" + std::string(key) + "': expected a string, found " + kind(n));
  return n.as_string()->get();
}

Vec3 TomlReader::vec3(const toml::node& n, std::string_view key) const {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3)
    fail(n, "'" + std::string(key) + "': expected an array of 3 numbers [x, y, z], found " +
                (a ? "an array of " + std::to_string(a->size()) : kind(n)));
  return {number((*a)[0], key), number((*a)[1], key), number((*a)[2], key)};
}

const toml::table& TomlReader::table(const toml::node& n, std::string_view key) const {
  if (!n.is_table()) fail(n, "'" + std::string(key) + "': expected a table, found " + kind(n));
  return *n.as_table();
}

std::vector<const toml::table*> TomlReader::tables(const toml::node& n,
                                                   std::string_view key) const {
  if (n.is_table()) return {n.as_table()};
  const toml::array* a = n.as_array();
  if (!a)
    fail(n, "'" + std::string(key) + "': expected [[" + std::string(key) + "]] tables, found " +
                kind(n));
  std::vector<const toml::table*> out;
  for (const toml::node& e : *a) out.push_back(&table(e, key));
  return out;
}

void TomlReader::check_keys(const toml::table& t, std::span<const char* const> known,
                            std::string_view what) const {
  std::vector<std::string> names(known.begin(), known.end());
  for (auto&& [key, value] : t) {
    bool ok = false;
    for (const char* k : known) ok = ok || key.str() == k;
    if (!ok) {
      throw Error(at(key.source()), "unknown key " + describe_token(key.str()) + " in " +
                                        std::string(what) + did_you_mean(key.str(), names));
    }
  }
}

const toml::node& TomlReader::required(const toml::table& t, std::string_view key,
                                       std::string_view what) const {
  const toml::node* n = t.get(key);
  if (!n) throw Error(at(t.source()), std::string(what) + " has no '" + std::string(key) + "'");
  return *n;
}

}  // namespace shaker::scene
