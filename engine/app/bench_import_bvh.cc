#include <chrono>
#include <ctime>
#include <fstream>
#include <ostream>
#include <span>
#include <sstream>
#include <string>

#include "core/error.h"
#include "io/import_bvh.h"
#include "io/import_quality.h"
#include "io/pin_plants.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

// Parse + retarget + resample of one file, from text in memory (the disk read is not timed);
// then a line for --clean on the result.
// the best of several runs, so a busy machine shows its real speed. cpu_ms is the process's
// CPU time of that run: on a machine shared with other jobs it is what the work itself took.
int bench_import_bvh(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (args.size() != 1) throw Error("usage: shaker bench import-bvh FILE");
  std::ifstream in(args[0], std::ios::binary);
  if (!in) throw Error("cannot open BVH file '" + args[0] + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const CharacterModel& h = humanoid();
  ImportOptions opt;
  opt.fps = 30.0;
  opt.footsteps = false;
  auto cpu_ms = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
  };
  double best = 1e300, best_cpu = 0.0;
  int frames = 0;
  for (int run = 0; run < 10; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_ms();
    const BvhMotion m = parse_bvh(text, args[0]);
    const ImportedMotion r = import_bvh(m, h, opt);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (ms < best) {
      best = ms;
      best_cpu = cpu_ms() - c0;
    }
    frames = m.frame_count;
    if (r.frames.frame_count < 1) throw Error("import produced no frames");
  }
  out << "import-bvh: frames=" << frames << " ms=" << best << " cpu_ms=" << best_cpu << "\n";
  // --clean on the same 30 fps result: footstep detection and the plants pinned through the
  // constraint engine, one run on one thread (CPU time of this thread).
  opt.footsteps = true;
  ImportedMotion m = import_bvh(parse_bvh(text, args[0]), h, opt);
  timespec t0{}, t1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  const CleanedPlants p = clean_plants(h, m.frames, m.footsteps, 1);
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  const double clean_ms =
      double(t1.tv_sec - t0.tv_sec) * 1e3 + double(t1.tv_nsec - t0.tv_nsec) * 1e-6;
  // Skate on each motion's own contacts (io/import_quality.h), outside the timing.
  const quality::Metrics before = imported_quality(h, m.frames);
  const quality::Metrics after = imported_quality(h, p.frames());
  out << "import-bvh-clean: frames=" << m.frames.frame_count << " plants=" << m.footsteps.size()
      << " solved_frames=" << p.capture.constrained_frames + p.own.constrained_frames
      << " unsolved=" << p.capture.unsolved_frames.size() + p.own.unsolved_frames.size()
      << " skate_mm=" << before.skate_mm << "->" << after.skate_mm
      << " skate_p95_mm=" << before.skate_p95_mm << "->" << after.skate_p95_mm << " ms=" << clean_ms
      << "\n";
  return 0;
}

}  // namespace shaker::app
