// Clip-trajectory (thesis 5.1.4, the jump motion model's operator): between take-off and
// landing, the root translation is replaced so that the whole actor's centre of mass follows the
// ballistic parabola (gravity along -y) from its position at take-off to its position at
// landing; the rest of the motion is kept. The centre of mass moves rigidly with the root, so
// the new root is root(t) + c(t) - com(t), exact at every instant.
#pragma once

#include "clip/clip.h"

namespace shaker {

class ClipTrajectory final : public Clip {
 public:
  // Throws shaker::Error for a null operand, non-finite times or take-off not before landing,
  // times outside the operand's interval, a non-positive gravity, or an operand that does not
  // define every group at take-off and landing (the centre of mass needs the whole body).
  ClipTrajectory(ClipPtr clip, double takeoff, double landing, double gravity = 9.81);

  TimeInterval interval() const override { return clip_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override {
    return clip_->defined_groups(t, below);
  }
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;

  // The ballistic centre of mass at t in [takeoff, landing].
  Vec3 centre_of_mass_path(double t) const;
  const Vec3& launch_velocity() const { return v0_; }
  double takeoff() const { return t0_; }
  double landing() const { return t1_; }

 private:
  ClipPtr clip_;
  double t0_, t1_, g_;
  Vec3 c0_, v0_;
};

ClipPtr make_trajectory(ClipPtr clip, double takeoff, double landing, double gravity = 9.81);

}  // namespace shaker
