#include "io/foot_pops.h"

#include <algorithm>

#include "core/math.h"
#include "io/footsteps.h"
#include "quality/metrics.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

FootPath foot_path(const CharacterModel& model, const SampledFrames& f, int foot,
                   const std::array<ik::ActorPoint, 2>& points) {
  FootPath path;
  Pose pose;
  const int n = model.bodypart_count();
  Transform world[kMaxBodyparts];
  for (int i = 0; i < f.frame_count; ++i) {
    sampled_pose(f, i, n, pose);
    world_transforms(model, pose, std::span<Transform>(world, n));
    for (int h = 0; h < 2; ++h)
      path.handle[h].push_back(world[points[h].bodypart].apply(points[h].local));
    path.sole.push_back(foot_lowest_point(model, std::span<const Transform>(world, n), foot));
  }
  return path;
}

std::array<double, 2> foot_pops(const CharacterModel& model, const SampledFrames& frames,
                                const Leg& leg, int first, int last) {
  quality::MotionFrames m{&model, frames.fps, frames.start, {}};
  m.poses.resize(last - first + 1);
  for (int f = first; f <= last; ++f)
    sampled_pose(frames, f, model.bodypart_count(), m.poses[f - first]);
  std::array<double, 2> out{};
  for (const quality::HandlePop& p : quality::handle_pop_ratios(m)) {
    if (p.handle == leg.heel->name) out[0] = p.pop_ratio;
    if (p.handle == leg.ball->name) out[1] = p.pop_ratio;
  }
  return out;
}

bool foot_pops_more(const CharacterModel& model, const SampledFrames& before,
                    const SampledFrames& after, const Leg& leg, int first, int last) {
  first = std::max(0, first - kFootPopWindow);
  last = std::min(before.frame_count - 1, last + kFootPopWindow);
  const std::array<double, 2> was = foot_pops(model, before, leg, first, last);
  const std::array<double, 2> now = foot_pops(model, after, leg, first, last);
  for (int h = 0; h < 2; ++h)
    if (now[h] > std::max(kSmoothPop, was[h]) + kPopTie) return true;
  return false;
}

double widest_turn(const CharacterModel& model, const SampledFrames& a, const SampledFrames& b,
                   int f) {
  const int n = model.bodypart_count();
  double widest = 0.0;
  for (int j = 0; j < n; ++j) {
    const size_t at = size_t(f) * n + j;
    widest = std::max(widest, angle_between(quat_exp(a.rotations[at]), quat_exp(b.rotations[at])));
  }
  return widest;
}

}  // namespace shaker
