#include "io/output_files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/text_file.h"

namespace shaker {

namespace {

std::string temporary(const std::string& path) { return path + ".tmp"; }

// Writes bytes to path; "" on success, else why not.
std::string write_one(const std::string& path, const std::string& bytes) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return std::strerror(errno);
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (written && closed) return "";
  return std::strerror(written ? errno : err);
}

void remove_all(std::span<const OutputFile> files, size_t renamed, size_t written) {
  std::error_code ec;
  for (size_t i = 0; i < renamed; ++i) std::filesystem::remove(files[i].path, ec);
  for (size_t i = renamed; i < written; ++i) std::filesystem::remove(temporary(files[i].path), ec);
}

}  // namespace

void write_output_files(std::span<const OutputFile> files) {
  std::vector<std::string> created;
  for (const OutputFile& f : files) {
    const std::vector<std::string> more = create_parent_folders(f.path);
    created.insert(created.end(), more.begin(), more.end());
  }
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string why = write_one(temporary(files[i].path), files[i].bytes);
    if (!why.empty()) {
      remove_all(files, 0, i + 1);
      remove_created_folders(created);
      throw Error("cannot write '" + files[i].path + "': " + why);
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(temporary(files[i].path), files[i].path, ec);
    if (ec) {
      remove_all(files, i, files.size());
      remove_created_folders(created);
      throw Error("cannot write '" + files[i].path + "': " + ec.message());
    }
  }
}

}  // namespace shaker
