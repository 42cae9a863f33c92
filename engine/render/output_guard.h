// What keeps a failed or interrupted render from leaving debris (issue 10's output hygiene):
//   check_output_dir     before any work, whether the output folder can be written — without
//                        creating it, so a command refused later leaves no empty folder;
//   InterruptGuard       SIGINT and SIGTERM during a render become a shaker::Error at the next
//                        frame, so the staging is removed as on any other failure;
//   remove_stale_staging staging that a process which no longer exists left behind (killed
//                        with SIGKILL, a power cut) goes at the next render into the folder.
#pragma once

#include <string>

namespace shaker::render {

// The hidden names of a render's staging and of the writability probe; PID follows the prefix.
inline constexpr const char* kStagingPrefix = ".shaker-staging-";
inline constexpr const char* kProbePrefix = ".shaker-write-test-";

// Throws shaker::Error "cannot write to output directory 'D': <reason>" when `dir` is not a
// folder that can be written, or, when missing, cannot be made in its nearest existing ancestor.
void check_output_dir(const std::string& dir);

class InterruptGuard {
 public:
  InterruptGuard();   // catches SIGINT and SIGTERM
  ~InterruptGuard();  // restores what was there before
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // Throws shaker::Error "interrupted by SIGTERM: nothing was written" once a signal came.
  void check() const;
};

// Removes DIR/.shaker-staging-PID-* and DIR/.shaker-write-test-PID of every PID that is not a
// running process. Returns how many entries it removed.
int remove_stale_staging(const std::string& dir);

}  // namespace shaker::render
