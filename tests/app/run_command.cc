#include "run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace shaker::test {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

CommandResult run_shaker(const std::string& args) {
  char dir[] = "/tmp/shaker-cli-XXXXXX";
  CommandResult r;
  if (!mkdtemp(dir)) return r;
  const std::string out = std::string(dir) + "/out", err = std::string(dir) + "/err";
  const std::string cmd = std::string(SHAKER_EXE) + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  rmdir(dir);
  return r;
}

MergedResult run_shaker_merged(const std::string& args, const std::string& env) {
  const std::string cmd = env + " " + std::string(SHAKER_EXE) + " " + args + " 2>&1";
  MergedResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace shaker::test
