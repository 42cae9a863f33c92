#include "clip/trajectory.h"

#include <cmath>
#include <string>

#include "clip/pose_blend.h"
#include "core/error.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

ClipTrajectory::ClipTrajectory(ClipPtr clip, double takeoff, double landing, double gravity)
    : Clip(clip ? clip->model() : throw Error("trajectory: the operand clip is null")),
      clip_(std::move(clip)),
      t0_(takeoff),
      t1_(landing),
      g_(gravity) {
  if (!std::isfinite(t0_) || !std::isfinite(t1_) || !(t0_ < t1_))
    throw Error("trajectory: take-off must come before landing (found " + std::to_string(t0_) +
                " s and " + std::to_string(t1_) + " s)");
  const TimeInterval iv = clip_->interval();
  if (t0_ < iv.start || t1_ > iv.end)
    throw Error("trajectory: take-off and landing must lie within the clip's interval [" +
                std::to_string(iv.start) + ", " + std::to_string(iv.end) + "] s");
  if (!(g_ > 0.0) || !std::isfinite(g_)) throw Error("trajectory: gravity must be positive");
  if (!clip_->full_complement(t0_) || !clip_->full_complement(t1_))
    throw Error("trajectory: the clip must define every group at take-off and landing");
  Pose p;
  clip_->pose(t0_, p);
  c0_ = centre_of_mass(model(), p);
  clip_->pose(t1_, p);
  const Vec3 c1 = centre_of_mass(model(), p);
  const double T = t1_ - t0_;
  // c(t) = c0 + v0 s - g s^2 / 2 (y up) reaches c1 at s = T.
  v0_ = (c1 - c0_) / T + Vec3(0.0, 0.5 * g_ * T, 0.0);
}

Vec3 ClipTrajectory::centre_of_mass_path(double t) const {
  const double s = t - t0_;
  return c0_ + v0_ * s - Vec3(0.0, 0.5 * g_ * s * s, 0.0);
}

void ClipTrajectory::evaluate(double t, GroupSet groups, Pose& out,
                              const BelowLevels* below) const {
  if (!(t > t0_ && t < t1_) || !has_group(groups, root_group(model())))
    return clip_->evaluate(t, groups, out, below);
  const GroupSet all = model().all_groups();
  require_groups(all, clip_->defined_groups(t, below), t);
  Pose p;
  clip_->evaluate(t, all, p, below);
  p.root += centre_of_mass_path(t) - centre_of_mass(model(), p);
  copy_groups(model(), groups, p, out);
}

ClipPtr make_trajectory(ClipPtr clip, double takeoff, double landing, double gravity) {
  return std::make_shared<const ClipTrajectory>(std::move(clip), takeoff, landing, gravity);
}

}  // namespace shaker
