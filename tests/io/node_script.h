// Runs one of the tests' Node scripts (tests/io/*.mjs) and captures what it prints.
#pragma once

#include <string>

namespace shaker::testing {

struct NodeRun {
  std::string output;  // stdout and stderr together
  int status = -1;     // pclose's: 0 when the script exited 0
};

// `node SHAKER_SOURCE_DIR/tests/io/SCRIPT ARGS` (ARGS as the shell splits them).
NodeRun run_node_script(const std::string& script, const std::string& args);

}  // namespace shaker::testing
