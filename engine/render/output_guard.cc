#include "render/output_guard.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace shaker::render {

namespace fs = std::filesystem;

namespace {

volatile sig_atomic_t g_signal = 0;
struct sigaction g_old_int, g_old_term;

void on_signal(int sig) { g_signal = sig; }

[[noreturn]] void cannot_write(const std::string& dir, const std::string& why) {
  throw Error("cannot write to output directory '" + dir + "': " + why);
}

// A process with this id exists (perhaps another user's: EPERM).
bool alive(long pid) { return pid > 0 && (kill(pid_t(pid), 0) == 0 || errno == EPERM); }

// The PID after `prefix` in `name`, or -1.
long pid_after(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return -1;
  size_t end = prefix.size();
  while (end < name.size() && name[end] >= '0' && name[end] <= '9') ++end;
  if (end == prefix.size() || end - prefix.size() > 9) return -1;
  return std::stol(name.substr(prefix.size(), end - prefix.size()));
}

}  // namespace

void check_output_dir(const std::string& dir) {
  if (dir.empty()) throw Error("no output directory given");
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) {
    cannot_write(dir, fs::path(dir) == existing ? "it is not a directory"
                                                : "'" + existing.string() + "' is not a directory");
  }
  // access() answers for the real user; creating a file answers for what will actually happen.
  const std::string probe = (existing / (kProbePrefix + std::to_string(getpid()))).string();
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) cannot_write(dir, std::strerror(errno));
  std::fclose(f);
  std::remove(probe.c_str());
}

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

void InterruptGuard::check() const {
  if (g_signal == 0) return;
  const int sig = g_signal;
  throw Error(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
              ": nothing was written");
}

int remove_stale_staging(const std::string& dir) {
  std::error_code ec;
  int removed = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    long pid = pid_after(name, kStagingPrefix);
    if (pid < 0) pid = pid_after(name, kProbePrefix);
    if (pid < 0 || alive(pid)) continue;
    std::error_code rm;
    if (fs::remove_all(e.path(), rm) > 0) ++removed;
  }
  return removed;
}

}  // namespace shaker::render
