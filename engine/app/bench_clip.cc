#include <chrono>
#include <ostream>
#include <span>
#include <string>

#include "clip/keyframed_primitive.h"
#include "core/error.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

// Placeholder measurement of a keyframed primitive until the clip operators land; the clip
// operators' work replaces it with the 10-operator throw-like expression.
int bench_clip(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty()) throw Error("unexpected argument '" + args[0] + "'");
  const CharacterModel& h = humanoid();
  KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  for (int b = 0; b < h.bodypart_count(); ++b) {
    c.rotations[b] = {{0.0, 0.5, 1.0},
                      {identity_quat(), quat_exp(Vec3(0.1, 0.05, 0.02)), identity_quat()}};
  }
  const KeyframedPrimitive clip(h, c);
  Pose p;
  const int n = 200000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) clip.pose((i % 1000) * 1e-3, p);
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
  out << "clip: keyframed_pose_us=" << us << "\n";
  return 0;
}

}  // namespace shaker::app
