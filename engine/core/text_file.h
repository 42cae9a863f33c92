// Reading a whole input file, and writing an output one, with the messages every command gives
// (issue 10's output hygiene): a directory says it is one, a file that cannot be opened says why
// (the system's reason), and a file over the reader's limit says so before anything is read.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shaker {

// The bytes of the file at `path`, a `what` file ("style", "BVH", "scene"...) of at most
// `max_bytes`. Throws shaker::Error located at the path.
std::string read_text_file(const std::string& path, std::string_view what, size_t max_bytes);

// The folders missing on the way to `path`'s folder, created (the one rule for every command's
// --out: missing folders are made), outermost first; remove_created_folders undoes it.
std::vector<std::string> create_parent_folders(const std::string& path);
void remove_created_folders(const std::vector<std::string>& created);

// Writes `bytes` to `path` all or nothing: to path + ".tmp" beside it, then renamed into place;
// missing folders are created. A failure removes what it made and throws shaker::Error with the
// system's reason, naming the `what` file.
void write_text_file(const std::string& path, std::string_view bytes, std::string_view what);

}  // namespace shaker
