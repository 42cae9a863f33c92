// Runs the shaker binary in a test and captures its output and exit status.
#pragma once

#include <string>

namespace shaker::test {

struct CommandResult {
  int status = -1;     // exit status
  std::string out;     // stdout
  std::string err;     // stderr
};

// Runs `SHAKER_EXE args` through /bin/sh (args are passed verbatim, so quote them).
CommandResult run_shaker(const std::string& args);

}  // namespace shaker::test
