// `shaker bench parse`: the worst inputs the size limits admit, through parse and validate. Each
// kind runs in a child process so that its peak resident memory (getrusage's ru_maxrss) is its
// own; mb is that peak less the resident size once the input text was built, so it is what
// parsing and validating cost beyond holding the text (docs/input-limits.md states the bound).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <ostream>
#include <span>
#include <string>

#include "app/bench_timing.h"
#include "core/error.h"
#include "io/bvh.h"
#include "motion/motion_model.h"
#include "skeleton/humanoid.h"
#include "style/style_lexer.h"
#include "style/style_parser.h"
#include "style/style_validator.h"

namespace shaker::app {

namespace {

constexpr int kDefaults = 1000000;

// A style of 10^6 parameter defaults, as close to the 64 MiB limit as 10^6 lines allow: each
// name is long enough to leave the short-string buffer, each line gives three numbers.
std::string many_defaults_style() {
  std::string s = "style bench\nmotion-model bench\ncharacter humanoid\ndefaults\n";
  const size_t line = (kMaxStyleBytes - 4096) / kDefaults;  // bytes per defaults line
  const std::string values = " 0.125 -1.5 2.25\n";
  char name[32];
  for (int i = 0; i < kDefaults; ++i) {
    std::snprintf(name, sizeof name, "  p%07d", i);
    s += name;
    s.append(line - values.size() - 10, 'x');  // 10: the indent, 'p' and the digits
    s += values;
  }
  s += "end\nbase-motion b\n  key-times a 0 b 1\n  key 0\n    Neck 0 0\n  end\n"
       "  key 1\n    Neck 10 -5\n  end\nend\n";
  return s;
}

// The parse and validate that `shaker validate` does, every finding collected.
std::string parse_and_validate_style(const std::string& text) {
  const ParsedStyle p = parse_style_syntax(text, "bench.style", humanoid());
  const auto req = find_motion_model_requirements(p.style.motion_model);
  const std::vector<Error> errors =
      validate_style(p.style, humanoid(), req ? &*req : nullptr, &p.where);
  return "defaults=" + std::to_string(p.style.defaults.size()) +
         " findings=" + std::to_string(errors.size());
}

// One 64 MiB line: a channel name that fills the file (a 10 MB one took 3.4 s to be refused).
std::string one_line_bvh() {
  std::string s = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 1 ";
  s.append((64u << 20) - s.size(), 'X');
  return s;
}

// 64 MiB of frames of the shortest values ("0 "): the most values, and so the most memory, a
// BVH file of that size can hold.
std::string many_values_bvh() {
  const std::string header =
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\n";
  const std::string frame = "0 0 0 0 0 0\n";
  const size_t frames = ((64u << 20) - header.size() - 64) / frame.size();
  std::string s = header + "Frames: " + std::to_string(frames) + "\nFrame Time: 0.01\n";
  s.reserve(64u << 20);
  for (size_t f = 0; f < frames; ++f) s += frame;
  return s;
}

std::string parse_bvh_text(const std::string& text) {
  try {
    const BvhMotion m = parse_bvh(text, "bench.bvh");
    return "values=" + std::to_string(m.values.size());
  } catch (const Error& e) {
    return "refused (" + std::string(e.what()).substr(0, 100) + ")";
  }
}

long resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

struct Kind {
  const char* name;
  std::function<std::string()> make;
  std::function<std::string(const std::string&)> run;
};

// Runs one kind in a child; the child writes its figures line to a pipe.
std::string run_child(const Kind& k) {
  int fd[2];
  if (pipe(fd) != 0) throw Error("bench parse: cannot create a pipe");
  const pid_t pid = fork();
  if (pid < 0) throw Error("bench parse: cannot fork");
  if (pid == 0) {
    close(fd[0]);
    std::string line;
    try {
      const std::string text = k.make();
      const long base = resident_bytes();
      const double t0 = thread_cpu_seconds();
      const std::string outcome = k.run(text);
      const double ms = (thread_cpu_seconds() - t0) * 1e3;
      rusage u{};
      getrusage(RUSAGE_SELF, &u);
      const double extra = std::max(0.0, double(u.ru_maxrss) * 1024.0 - double(base));
      line = std::string("parse: kind=") + k.name + " bytes=" + std::to_string(text.size()) +
             " ms=" + fixed(ms, 0) + " mb=" + fixed(extra / (1 << 20), 1) +
             " per_byte=" + fixed(extra / double(text.size()), 2) + " " + outcome + "\n";
    } catch (const std::exception& e) {
      line = std::string("parse: kind=") + k.name + " failed: " + e.what() + "\n";
    }
    (void)!write(fd[1], line.data(), line.size());
    _exit(0);
  }
  close(fd[1]);
  std::string line;
  char buf[512];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) line.append(buf, size_t(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (line.empty()) throw Error(std::string("bench parse: the ") + k.name + " run died");
  return line;
}

}  // namespace

int bench_parse(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty()) throw Error("unexpected argument " + describe_token(args[0]));
  motion::register_style_requirements();
  const Kind kinds[] = {
      {"style", many_defaults_style, parse_and_validate_style},
      {"bvh", one_line_bvh, parse_bvh_text},
      {"bvh-values", many_values_bvh, parse_bvh_text},
  };
  for (const Kind& k : kinds) {
    out << run_child(k);
    out.flush();
  }
  return 0;
}

}  // namespace shaker::app
