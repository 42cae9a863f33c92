#include "trajectory_files.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shaker::test {

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  size_t a = 0;
  for (size_t b; (b = line.find(sep, a)) != std::string::npos; a = b + 1)
    cells.push_back(line.substr(a, b - a));
  cells.push_back(line.substr(a));
  return cells;
}

// The text after "'key': " in a Python dict literal, up to the next ", '" or "}".
std::string dict_value(const std::string& dict, const std::string& key) {
  const std::string k = "'" + key + "': ";
  const size_t at = dict.find(k);
  if (at == std::string::npos) return "";
  const size_t from = at + k.size();
  const size_t paren = dict[from] == '(' ? dict.find(')', from) + 1 : std::string::npos;
  const size_t end = paren != std::string::npos ? paren : dict.find_first_of(",}", from);
  return dict.substr(from, end - from);
}

Table failed(const std::string& why) {
  Table t;
  t.error = why;
  return t;
}

}  // namespace

Table read_npy(const std::string& b) {
  Table t;
  if (b.size() < 10 || b.compare(0, 6, "\x93NUMPY") != 0) return failed("no magic");
  if (b[6] != 1 || b[7] != 0) return failed("not version 1.0");
  const size_t len = uint8_t(b[8]) | size_t(uint8_t(b[9])) << 8;
  if ((10 + len) % 64 != 0) return failed("data not aligned to 64 bytes");
  if (b.size() < 10 + len || b[10 + len - 1] != '\n') return failed("header not ended");
  const std::string dict = b.substr(10, len);
  if (dict_value(dict, "descr") != "'<f8'") return failed("descr is not '<f8'");
  if (dict_value(dict, "fortran_order") != "False") return failed("not C order");
  const std::string shape = dict_value(dict, "shape");
  if (std::sscanf(shape.c_str(), "(%d, %d)", &t.rows, &t.cols) != 2)
    return failed("shape " + shape + " is not two-dimensional");
  const size_t n = size_t(t.rows) * t.cols;
  if (b.size() != 10 + len + 8 * n) return failed("data size does not match the shape");
  t.values.resize(n);
  for (size_t i = 0; i < n; ++i) {
    uint64_t bits = 0;
    for (int k = 7; k >= 0; --k) bits = bits << 8 | uint8_t(b[10 + len + 8 * i + k]);
    std::memcpy(&t.values[i], &bits, 8);
  }
  return t;
}

Table read_csv(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return failed("empty");
  t.columns = split(line, ',');
  t.cols = int(t.columns.size());
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line, ',');
    if (int(cells.size()) != t.cols)
      return failed("row " + std::to_string(t.rows + 1) + " has " + std::to_string(cells.size()) +
                    " cells");
    for (const std::string& c : cells) {
      double v = 0.0;
      const auto r = std::from_chars(c.data(), c.data() + c.size(), v);
      if (r.ec != std::errc() || r.ptr != c.data() + c.size())
        return failed("'" + c + "' is not a number");
      t.values.push_back(v);
    }
    ++t.rows;
  }
  return t;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scratch_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::path(SHAKER_BINARY_DIR) / "tests" / "io" / "motion_export" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

std::string shared_trial(const std::string& file) {
  const std::filesystem::path p = std::filesystem::path(SHAKER_SHARED_DIR) / "mocap/cmu" / file;
  return std::filesystem::exists(p) ? p.string() : "";
}

}  // namespace shaker::test
