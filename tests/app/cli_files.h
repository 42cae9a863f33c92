// Files around a command run in a test: a fresh scratch folder, a file's bytes, a folder's
// listing, and a substring check for reports.
#pragma once

#include <string>
#include <vector>

namespace shaker::test {

// SHAKER_BINARY_DIR/group/name, emptied and created.
std::string scratch_folder(const std::string& group, const std::string& name);
std::string slurp(const std::string& path);
// The names in a folder, sorted.
std::vector<std::string> files_in(const std::string& dir);
bool has(const std::string& text, const std::string& part);

}  // namespace shaker::test
