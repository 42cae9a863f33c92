// A set of output files written all or nothing: each goes to a temporary name beside it
// (path + ".tmp", in the destination folder, so the rename stays on one file system), and only
// when every one is written are they renamed into place. A failure removes what was written and
// throws, so a failed command leaves no partial output. Missing folders are created (and removed
// again on a failure).
#pragma once

#include <span>
#include <string>

namespace shaker {

struct OutputFile {
  std::string path;
  std::string bytes;
};

// Throws shaker::Error naming the file that could not be written or renamed.
void write_output_files(std::span<const OutputFile> files);

}  // namespace shaker
