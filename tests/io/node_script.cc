#include "node_script.h"

#include <cstdio>

namespace shaker::testing {

NodeRun run_node_script(const std::string& script, const std::string& args) {
  const std::string command =
      "node " + std::string(SHAKER_SOURCE_DIR) + "/tests/io/" + script + " " + args + " 2>&1";
  NodeRun r;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  r.status = pclose(p);
  return r;
}

}  // namespace shaker::testing
