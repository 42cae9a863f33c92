#include <algorithm>
#include <ctime>
#include <ostream>
#include <span>
#include <sstream>
#include <string>
#include <thread>

#include "app/bench_timing.h"
#include "core/error.h"
#include "fixtures/example_motions.h"
#include "ik/constraint_engine.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

// `shaker bench cleanup`: the constraint engine (thesis 7.3.2) on a 60 s, 30 fps rough-cut with
// both feet planted and a right-hand goal switching every second. The summary line's ms is the
// CPU time of one single-threaded run on the calling thread (best of three); a line before it
// gives the wall time on every hardware thread.
int bench_cleanup(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty()) throw Error("usage: shaker bench cleanup (takes no arguments)");
  const CharacterModel& h = humanoid();
  const ik::ExampleScene scene = ik::example_planted_scene(h, 60.0);
  ik::ConstraintEngineOptions one;
  double best = HUGE_VAL;
  ik::ConstraintEngineResult r;
  for (int run = 0; run < 3; ++run) {
    const double t0 = thread_cpu_seconds();
    r = ik::run_constraint_engine(scene.rough_cut, scene.constraints, {}, one);
    best = std::min(best, thread_cpu_seconds() - t0);
  }
  ik::ConstraintEngineOptions all;
  all.threads = 0;
  const double w0 = wall_seconds();
  const ik::ConstraintEngineResult ra =
      ik::run_constraint_engine(scene.rough_cut, scene.constraints, {}, all);
  const double wall = wall_seconds() - w0;
  const int frames = r.final_cut->frames().frame_count;
  out << "cleanup-detail: constraints=" << scene.constraints.size() << " warp_keys=" << r.warp_keys
      << " constrained_frames=" << r.constrained_frames
      << " unsolved_frames=" << r.unsolved_frames.size()
      << " max_residual_mm=" << fixed(1000.0 * r.max_residual, 4) << " iterations_per_frame="
      << fixed(double(r.iterations) / std::max(1, r.constrained_frames), 2)
      << " us_per_frame=" << fixed(1e6 * best / frames, 1)
      << " threads=" << std::max(1u, std::thread::hardware_concurrency())
      << " wall_ms_all_threads=" << fixed(1000.0 * wall, 1) << " same_as_one_thread="
      << (ra.final_cut->frames().rotations == r.final_cut->frames().rotations &&
                  ra.final_cut->frames().root == r.final_cut->frames().root
              ? "yes"
              : "no")
      << "\n";
  out << "cleanup: frames=" << frames << " ms=" << fixed(1000.0 * best, 1) << "\n";
  return 0;
}

}  // namespace shaker::app
