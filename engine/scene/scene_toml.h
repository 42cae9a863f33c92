// Reading the scene file's TOML nodes (toml++, Debian's libtomlplusplus-dev: every node and key
// carries its line and column, docs/scene-format.md says why TOML): typed values with the
// node's file:line:column in every error, and each table's keys checked against its keyword
// table. Internal to the scene module's file readers.
#pragma once

#include <toml++/toml.h>

#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/math.h"

namespace shaker::scene {

struct TomlReader {
  std::string file;

  SourceLocation at(const toml::source_region& r) const {
    return {file, int(r.begin.line), int(r.begin.column)};
  }
  SourceLocation at(const toml::node& n) const { return at(n.source()); }
  [[noreturn]] void fail(const toml::node& n, const std::string& message) const {
    throw Error(at(n), message);
  }

  // "a string", "an array"... as messages name what was found.
  static std::string kind(const toml::node& n);

  double number(const toml::node& n, std::string_view key) const;
  // A number in [min, max] (unit as messages write it).
  double number_in(const toml::node& n, std::string_view key, double min, double max,
                   std::string_view unit) const;
  int integer(const toml::node& n, std::string_view key) const;
  bool boolean(const toml::node& n, std::string_view key) const;
  const std::string& text(const toml::node& n, std::string_view key) const;
  Vec3 vec3(const toml::node& n, std::string_view key) const;
  const toml::table& table(const toml::node& n, std::string_view key) const;
  // A table, or an array of tables (`[[actor]]`): each table, in order.
  std::vector<const toml::table*> tables(const toml::node& n, std::string_view key) const;

  // Throws at the first key of `t` not in `known`, naming the closest known key.
  void check_keys(const toml::table& t, std::span<const char* const> known,
                  std::string_view what) const;
  // The node under `key`; throws at the table when it is missing.
  const toml::node& required(const toml::table& t, std::string_view key,
                             std::string_view what) const;
};

// The row of `rows` (each with a `name`) that the string at `n` names; throws listing them all
// and the closest.
template <typename Row, size_t N>
const Row& keyword(const TomlReader& r, const toml::node& n, std::string_view key,
                   const Row (&rows)[N]) {
  const std::string& word = r.text(n, key);
  std::vector<std::string> names;
  for (const Row& row : rows) {
    if (word == row.name) return row;
    names.push_back(row.name);
  }
  std::string list;
  for (const std::string& s : names) list += (list.empty() ? "" : ", ") + s;
  r.fail(n, "'" + std::string(key) + "': expected one of " + list + ", got " +
                describe_token(word) + did_you_mean(word, names));
}

}  // namespace shaker::scene
