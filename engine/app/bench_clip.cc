#include <algorithm>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "app/bench_timing.h"
#include "core/error.h"
#include "fixtures/example_throw.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

// Median over repeated runs of the mean CPU time of one full-pose evaluation, in microseconds;
// times sweep the clip's interval.
double pose_us(const Clip& clip) {
  Pose pose;
  const TimeInterval iv = clip.interval();
  const int per_run = 20000, runs = 15;
  std::vector<double> us;
  double sink = 0.0;
  for (int r = 0; r < runs; ++r) {
    const double t0 = (thread_cpu_seconds() * 1e6);
    for (int i = 0; i < per_run; ++i) {
      clip.pose(iv.start + iv.duration() * ((i % 997) / 996.0), pose);
      sink += pose.root.x;
    }
    us.push_back(((thread_cpu_seconds() * 1e6) - t0) / per_run);
  }
  std::sort(us.begin(), us.end());
  return us[us.size() / 2] + 0.0 * sink;
}

}  // namespace

// `shaker bench clip`: full humanoid pose from one sampled primitive and from the ten-layer
// throw-like expression of thesis figure 5-3 (fixtures/example_throw.h).
int bench_clip(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty()) throw Error("unexpected argument " + describe_token(args[0]));
  const auto bases = make_example_throw_bases(humanoid());
  const double sampled = pose_us(*bases[0]);
  const double expr = pose_us(*make_example_throw(bases));
  out << "clip: sampled_pose_us=" << sampled << " expr10_pose_us=" << expr << "\n";
  return 0;
}

}  // namespace shaker::app
