#include <algorithm>
#include <cmath>
#include <ostream>
#include <span>
#include <string>

#include "app/bench_timing.h"
#include "core/error.h"
#include "io/contact_labels.h"
#include "io/import_bvh.h"
#include "io/joint_trajectory.h"
#include "io/motion_export.h"
#include "io/npy.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

// `shaker bench export-motion FILE`: what export-motion does beyond the import (parse, retarget
// and footsteps, timed once as import_ms) for FILE at 120 fps: ms is the qpos trajectory, the
// contact labels and the NPY bytes (--out X.npy, the disk left out), CPU time of this thread,
// best of 10; trajectory_with_qvel_ms the qpos and qvel trajectory alone, csv_ms the qpos as
// CSV text.
int bench_export_motion(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (args.size() != 1) throw Error("usage: shaker bench export-motion FILE");
  const CharacterModel& h = humanoid();
  ImportOptions opt;
  opt.fps = 120.0;
  const BvhMotion bvh = read_bvh_file(args[0]);
  const double i0 = thread_cpu_seconds();
  const ImportedMotion m = import_bvh(bvh, h, opt);
  const double import_ms = 1e3 * (thread_cpu_seconds() - i0);
  double best = HUGE_VAL, best_qvel = HUGE_VAL, best_csv = HUGE_VAL;
  size_t bytes = 0;
  for (int run = 0; run < 10; ++run) {
    const double t0 = thread_cpu_seconds();
    const JointTrajectory t = joint_trajectory(h, m.frames, false);
    const HandleContacts c = contact_labels(h, m.frames, m.footsteps);
    const std::string npy = format_npy(t.qpos, t.frame_count, t.layout.nq);
    const double t1 = thread_cpu_seconds();
    const JointTrajectory v = joint_trajectory(h, m.frames, true);
    const double t2 = thread_cpu_seconds();
    const std::string csv = format_trajectory_csv(qpos_names(t.layout), t.qpos, t.fps, t.start);
    const double t3 = thread_cpu_seconds();
    best = std::min(best, t1 - t0);
    best_qvel = std::min(best_qvel, t2 - t1);
    best_csv = std::min(best_csv, t3 - t2);
    bytes = npy.size() + csv.size() + c.heel[0].size() + v.qvel.size();
  }
  if (bytes == 0) throw Error("export produced nothing");
  out << "export-motion: frames=" << m.frames.frame_count << " ms=" << fixed(1e3 * best, 2)
      << " trajectory_with_qvel_ms=" << fixed(1e3 * best_qvel, 2)
      << " csv_ms=" << fixed(1e3 * best_csv, 2) << " import_ms=" << fixed(import_ms, 2) << "\n";
  return 0;
}

}  // namespace shaker::app
