// Runs the shaker binary in a test and captures its output and exit status.
#pragma once

#include <string>

namespace shaker::test {

struct CommandResult {
  int status = -1;  // exit status
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `SHAKER_EXE args` through /bin/sh (args are passed verbatim, so quote them).
CommandResult run_shaker(const std::string& args);

// Stdout and stderr interleaved in one stream, as a terminal shows them, for tests that check
// their order.
struct MergedResult {
  int status = -1;
  std::string output;
};

// `env` goes in front of the command (e.g. "env -u DISPLAY").
MergedResult run_shaker_merged(const std::string& args, const std::string& env = "");

}  // namespace shaker::test
