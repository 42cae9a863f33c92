// `shaker bench WHAT ...`: benchmarks that print figures (never asserted in tests). Each
// benchmark lives in its own bench_<what>.cc and has one row in bench_command.cc.
#pragma once

#include <iosfwd>
#include <span>
#include <string>

namespace shaker::app {

struct Benchmark {
  const char* name;
  const char* usage;  // "shaker bench NAME ARGS — what it measures"
  int (*run)(std::span<const std::string> args, std::ostream& out, std::ostream& err);
};

}  // namespace shaker::app
