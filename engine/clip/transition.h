// Clip-transition (thesis 6.1.5): the "glue" clip that carries an actor from one motion into the
// next. It plays over [start, end]: at `start` it is the predecessor's pose (where the
// predecessor's release-goal leaves the actor), at `end` the successor's (its achieve-goal), and
// each bodypart-group gets there by its own geometry (6.1.4.3):
//   - pose-to-pose: a cubic Hermite per motion curve (rotations in the tangent space of the start
//     pose) matching pose and velocity at both ends — the held check-watch arm goes straight on,
//     with no dip back towards rest (figure 6-2);
//   - blend: the predecessor's motion after `start` (its falling action, scaled to the
//     transition's duration) blended into the successor's prototype transition with an
//     ease-in/ease-out weight (6.1.2.1);
//   - warp: the successor's prototype transition space-warped so that it starts at the
//     predecessor's pose, the displacement easing out to zero at `end` (6.1.4.1).
// Choosing the geometry per group and the duration is the director's (motion/transition_plan.h);
// this clip only makes the motion. The successor is given already timed so that its
// achieve-goal plays at `end` (its prototype transition over [start, end]).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "clip/clip.h"
#include "core/spherical_curve.h"

namespace shaker {

enum class TransitionShape { kPoseToPose, kBlend, kWarp };
const char* transition_shape_name(TransitionShape shape);

struct TransitionSpec {
  ClipPtr from;  // the predecessor, in animation time
  ClipPtr to;    // the successor, in animation time, its transition-end instant at interval.end
  TimeInterval interval;
  GroupSet groups = kNoGroups;  // the groups the transition moves
  // Per group index; groups outside `groups` are ignored.
  std::array<TransitionShape, kMaxGroups> shapes{};
  // kBlend: the part of `from` blended in, played over `interval`; unset: [interval.start,
  // from's end] (its whole falling action).
  std::optional<TimeInterval> from_source;
};

class ClipTransition final : public Clip {
 public:
  // Throws shaker::Error for a null operand, operands of different character models, an
  // interval that is not finite or not longer than zero, an empty group set or one naming
  // groups the model lacks, operands that do not define the groups at the ends, and an empty
  // blend source.
  explicit ClipTransition(TransitionSpec spec);
  TimeInterval interval() const override { return spec_.interval; }
  GroupSet defined_groups(double, const BelowLevels* = nullptr) const override {
    return spec_.groups;
  }
  // Allocates nothing.
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  const TransitionSpec& spec() const { return spec_; }

 private:
  void evaluate_hermite(double s, GroupSet groups, Pose& out) const;
  void evaluate_blend(double t, double s, GroupSet groups, Pose& out) const;
  void evaluate_warp(double t, double s, GroupSet groups, Pose& out) const;

  TransitionSpec spec_;
  GroupSet hermite_ = kNoGroups, blend_ = kNoGroups, warp_ = kNoGroups;
  std::vector<SphericalCubic> rotations_;  // per bodypart: pose-to-pose, u = (t - start) / d
  Vec3 root_p0_{0.0}, root_m0_{0.0}, root_p1_{0.0}, root_m1_{0.0};  // m: d/du
  Pose from_start_, to_start_;  // warp: the displacement at `start` is from_start_ - to_start_
  TimeInterval from_source_;
};

ClipPtr make_transition(TransitionSpec spec);

}  // namespace shaker
