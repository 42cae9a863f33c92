#include "core/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace shaker {

namespace {

std::string mib(size_t bytes) {
  return bytes >= (size_t(1) << 20) ? std::to_string(bytes >> 20) + " MiB"
                                    : std::to_string(bytes) + " bytes";
}

}  // namespace

std::string read_text_file(const std::string& path, std::string_view what, size_t max_bytes) {
  const SourceLocation at{path, 0, 0};
  const std::string kind(what);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(at, "is a directory; expected a " + kind + " file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(at, "cannot open the " + kind + " file (" + std::strerror(errno) + ")");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(at, "cannot read the " + kind + " file (not a regular file)");
  if (size_t(size) > max_bytes) {
    throw Error(SourceLocation{path, 1, 1}, "expected at most " + mib(max_bytes) + " of " + kind +
                                                " text, found " + std::to_string(size) + " bytes");
  }
  std::string text(size_t(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  if (!in) throw Error(at, "cannot read the " + kind + " file (" + std::strerror(errno) + ")");
  return text;
}

std::vector<std::string> create_parent_folders(const std::string& path) {
  std::vector<std::string> missing;
  std::error_code ec;
  for (std::filesystem::path p = std::filesystem::path(path).parent_path();
       !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p.string());
  }
  for (size_t i = 0; i < missing.size(); ++i) {
    if (!std::filesystem::create_directory(missing[i], ec) && ec) {
      remove_created_folders({missing.begin(), missing.begin() + i});
      throw Error("cannot create the folder '" + missing[i] + "': " + ec.message());
    }
  }
  return missing;
}

void remove_created_folders(const std::vector<std::string>& created) {
  std::error_code ec;
  for (auto it = created.rbegin(); it != created.rend(); ++it) std::filesystem::remove(*it, ec);
}

void write_text_file(const std::string& path, std::string_view bytes, std::string_view what) {
  const std::vector<std::string> created = create_parent_folders(path);
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  std::string why;
  if (!f) {
    why = std::strerror(errno);
  } else {
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int write_errno = errno;
    if (std::fclose(f) != 0 || !written) why = std::strerror(written ? errno : write_errno);
  }
  std::error_code ec;
  if (why.empty()) {
    std::filesystem::rename(tmp, path, ec);
    if (ec) why = ec.message();
  }
  if (why.empty()) return;
  std::filesystem::remove(tmp, ec);
  remove_created_folders(created);
  throw Error(SourceLocation{path, 0, 0},
              "cannot write the " + std::string(what) + " file (" + why + ")");
}

}  // namespace shaker
