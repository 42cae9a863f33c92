#include <ostream>
#include <span>
#include <string>

#include "core/error.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

int run_skeleton(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty())
    throw Error("unexpected argument " + describe_token(args[0]) + " (shaker skeleton takes none)");
  out << humanoid_table();
  return 0;
}

}  // namespace shaker::app
