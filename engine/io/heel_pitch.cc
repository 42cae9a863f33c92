#include "io/heel_pitch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "core/error.h"
#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "io/foot_pops.h"
#include "io/footsteps.h"
#include "io/frame_range.h"
#include "io/legs.h"
#include "io/path_nail.h"
#include "quality/metrics.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

namespace {

// Only a stretch whose ball pops (its pop ratio over the stretch at least kPitchPop) is smoothed:
// each stretch smoothed cost the clean of 13_26 at 30 fps 13 ms over its 21 (69 -> 82 ms), and
// those whose ball popped less came out no smoother.
constexpr double kPitchPop = 3.0;

struct Stretch {
  int first = 0, last = 0;
};

// The frames a heel nail holds and no ball nail does, in runs at least `shortest` long.
std::vector<Stretch> heel_stretches(const std::vector<NailRun>& runs, int frames, int shortest) {
  std::array<std::vector<char>, 2> nailed = {std::vector<char>(frames, 0),
                                             std::vector<char>(frames, 0)};
  for (const NailRun& r : runs)
    std::fill(nailed[r.handle].begin() + r.first, nailed[r.handle].begin() + r.last + 1, 1);
  std::vector<Stretch> out;
  for (int f = 0; f < frames;) {
    if (!nailed[0][f] || nailed[1][f]) {
      ++f;
      continue;
    }
    int last = f;
    while (last + 1 < frames && nailed[0][last + 1] && !nailed[1][last + 1]) ++last;
    if (last - f + 1 >= shortest) out.push_back({f, last});
    f = last + 1;
  }
  return out;
}

// 0 at 0 and 1 at 1 with zero slope at both.
double smoothstep(double u) { return u * u * (3.0 - 2.0 * u); }

// The ball's targets over a stretch: its arm from the heel the mean of the arms `half` frames
// each side (within the stretch), its length the pinned one's, eased from the pinned arm at the
// stretch's ends (there the ball's path joins its nail or its free swing as pinned).
std::vector<Vec3> smoothed_ball(const Stretch& s, const FootPath& path, int half) {
  std::vector<Vec3> out;
  for (int f = s.first; f <= s.last; ++f) {
    Vec3 mean{0.0};
    const int a = std::max(s.first, f - half), b = std::min(s.last, f + half);
    for (int g = a; g <= b; ++g) mean += path.handle[1][g] - path.handle[0][g];
    mean /= double(b - a + 1);
    const Vec3 arm = path.handle[1][f] - path.handle[0][f];
    const double w =
        smoothstep(std::clamp(double(std::min(f - s.first, s.last - f)) / half, 0.0, 1.0));
    const Vec3 eased = (1.0 - w) * arm + w * mean;
    out.push_back(path.handle[0][f] + glm::normalize(eased) * glm::length(arm));
  }
  return out;
}

// Does the smoothed stretch fail: the heel off its nail by more than kHeelSlip (the leg at its
// reach: the engine's tolerance is finer, and 02_06's right heel at 30 fps, 0.05 mm off at frame
// 482, is no skate), a handle popping more around it, the sole deeper, a joint turned too far?
constexpr double kHeelSlip = 0.1e-3;  // metres

bool fails(const CharacterModel& model, const SampledFrames& pinned, const SampledFrames& smooth,
           const Leg& leg, const std::array<ik::ActorPoint, 2>& points, const FootPath& path,
           int foot, const Stretch& s) {
  if (foot_pops_more(model, pinned, smooth, leg, s.first, s.last)) return true;
  const int n = model.bodypart_count();
  Pose pose;
  Transform world[kMaxBodyparts];
  for (int f = s.first; f <= s.last; ++f) {
    sampled_pose(smooth, f, n, pose);
    world_transforms(model, pose, std::span<Transform>(world, n));
    const Vec3 heel = world[points[0].bodypart].apply(points[0].local);
    const double sole = foot_lowest_point(model, std::span<const Transform>(world, n), foot);
    if (glm::length(heel - path.handle[0][f]) > kHeelSlip ||
        sole < std::min(0.0, path.sole[f]) - kRampSink)
      return true;
    if (widest_turn(model, pinned, smooth, f) > kMaxRampTurn) return true;
  }
  return false;
}

}  // namespace

HeelPitch smooth_heel_pitch(const CharacterModel& model, const SampledFrames& pinned, int foot,
                            const std::vector<NailRun>& runs, GroupSet groups, int threads) {
  if (foot < 0 || foot > 1)
    throw Error("heel pitch: foot " + std::to_string(foot) + " is neither 0 (left) nor 1 (right)");
  for (const NailRun& r : runs)
    if (r.handle < 0 || r.handle > 1 || r.first < 0 || r.last < r.first ||
        r.last >= pinned.frame_count)
      throw Error("heel pitch: a nail of handle " + std::to_string(r.handle) + " over frames " +
                  std::to_string(r.first) + ".." + std::to_string(r.last) +
                  " is not a heel (0) or ball (1) nail within the " +
                  std::to_string(pinned.frame_count) + " frames");
  HeelPitch out;
  out.frames = pinned;
  const int half = std::max(1, int(std::lround(kPitchWindow * pinned.fps)));
  const Leg leg = character_legs(model)[foot];
  std::vector<Stretch> stretches = heel_stretches(runs, pinned.frame_count, 2 * half + 1);
  std::erase_if(stretches, [&](const Stretch& s) {
    return foot_pops(model, pinned, leg, s.first, s.last)[1] < kPitchPop;
  });
  if (stretches.empty()) return out;
  const std::array<ik::ActorPoint, 2> points = {ik::actor_point(model, leg.heel->name),
                                                ik::actor_point(model, leg.ball->name)};
  const FootPath path = foot_path(model, pinned, foot, points);
  ik::ConstraintEngineOptions options;
  options.fps = pinned.fps;
  options.threads = threads;
  const int n = model.bodypart_count();
  // Each stretch solved on its own frames: its targets meet `pinned` at its ends, so the engine's
  // keys there are the pinned poses (a solve over the whole motion cost 13_26's clean 7 ms).
  for (const Stretch& s : stretches) {
    const std::vector<ik::TimedConstraint> constraints = {
        path_nail(points[1], smoothed_ball(s, path, half), 0.0, pinned.fps, groups),
        path_nail(points[0],
                  std::vector<Vec3>(path.handle[0].begin() + s.first,
                                    path.handle[0].begin() + s.last + 1),
                  0.0, pinned.fps, groups)};
    const ik::ConstraintEngineResult r = ik::run_constraint_engine(
        std::make_shared<SampledPrimitive>(model, frame_range(pinned, s.first, s.last)),
        constraints, {}, options);
    const SampledFrames& solved = r.final_cut->frames();
    SampledFrames smooth = out.frames;
    for (int f = s.first + 1; f < s.last; ++f) {
      smooth.root[f] = solved.root[f - s.first];
      std::copy_n(solved.rotations.begin() + size_t(f - s.first) * n, n,
                  smooth.rotations.begin() + size_t(f) * n);
    }
    if (fails(model, out.frames, smooth, leg, points, path, foot, s)) {
      ++out.dropped;
      continue;
    }
    ++out.smoothed;
    out.frames = std::move(smooth);
  }
  return out;
}

}  // namespace shaker
