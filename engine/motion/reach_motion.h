// The execution shared by the models that put a palm on a point from a lattice of reaches
// (thesis 5.3.2.1-5.3.2.2): reach, and catch, which times and places a reach on a flying body.
// The base motions as one hand performs them (the other hand's mirrored), the box of their
// points (the hand's reach in the style), and the reach itself: scattered-data weights at the
// target, the key-times blended (the touch moved to a given time, the hold stretched), the
// blend fitted to the actor's stance, IK at touch and release through a space-warp.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "motion/action.h"

namespace shaker::motion {

// How far beyond its base motions' points a hand's target may go (its reach in the style).
inline constexpr double kReachMargin = 0.05;
// Palm within this of the target at touch.
inline constexpr double kReachPalmTolerance = 0.01;

struct ReachCandidate {
  Vec3 point;  // where the palm touches, actor frame
  ClipPtr clip;
  const BaseMotion* source = nullptr;
  bool mirrored = false;
};

// Every base motion of `style` as `hand` performs it.
std::vector<ReachCandidate> reach_candidates(const PreparedStyle& style, Handedness hand);

// The box of the candidates' points widened by kReachMargin.
struct ReachBox {
  Vec3 lo{0.0}, hi{0.0};
  bool contains(const Vec3& p) const;
  Vec3 clamp(const Vec3& p) const { return glm::clamp(p, lo, hi); }
};
ReachBox reach_box(std::span<const ReachCandidate> candidates);

// Seconds from start to touch of the blend at `local`.
double reach_touch_seconds(std::span<const ReachCandidate> candidates, const Vec3& local);

struct ReachRequest {
  Handedness hand = Handedness::kRight;
  Vec3 target{0.0};                  // world; inside the hand's box
  double hold = 0.0;                 // seconds, touch to release
  bool look = true;                  // the style's gaze invariants
  std::optional<double> touch_time;  // seconds of animation time; else the blend's
  const char* goal_name = "palm";
};

// `in` with the actor's frame over its feet when it stands on them (motion/stance.h's
// frame_over_feet, facing as the feet do): the reaches are authored from the rest stance, and
// the root's frame after a throw's follow-through (the hips turned 50 degrees over feet that
// stayed put) would have the reach step round to face where the hips did, away from its
// target. Otherwise (a foot in the air: a reach layered over a walk) `in` as it is.
ActionInputs standing_inputs(const ActionInputs& in);

// The reach's output: motion, key-times, invariants (plants, the palm nailed on the target from
// touch to release, the gaze), the palm goal at touch, its bracket.
MotionModelOutput reach_motion(const ActionInputs& in, std::span<const ReachCandidate> candidates,
                               const ReachRequest& request);

}  // namespace shaker::motion
