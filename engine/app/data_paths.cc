#include "app/data_paths.h"

#include <cstdlib>
#include <filesystem>

namespace shaker::app {

namespace fs = std::filesystem;

namespace {

bool has_styles(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "styles", ec);
}

}  // namespace

std::string data_dir() {
  if (const char* env = std::getenv("SHAKER_DATA_DIR"); env && *env) return env;
#ifdef SHAKER_SOURCE_DIR
  if (has_styles(SHAKER_SOURCE_DIR)) return SHAKER_SOURCE_DIR;
#endif
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    // An install puts the data in <prefix>/share/shaker beside <prefix>/bin/shaker.
    const fs::path share = exe.parent_path().parent_path() / "share" / "shaker";
    if (has_styles(share)) return share.string();
  }
  return ".";
}

std::string styles_dir() { return (fs::path(data_dir()) / "styles").string(); }

}  // namespace shaker::app
