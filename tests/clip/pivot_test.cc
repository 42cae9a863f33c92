// Clip-pivot: the pivot point stays fixed, the whole motion turns rigidly.
#include "clip/pivot.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "core/error.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::test {
namespace {

TEST(ClipPivot, KeepsThePivotFixedAndRotatesRigidly) {
  const CharacterModel& h = H();
  const auto base = keyframed_motion(1.0);
  const Handle& ball = h.handle("L_Foot.ball");
  const Vec3 pivot = handle_position(h, pose_of(*base, 0.0), ball);
  const Quat turn = axis_angle(Vec3(0, 1, 0), 0.5 * kPi);
  const Vec3 final_pos = pivot + Vec3(1.0, 0.0, 2.0);
  const ClipPivot pivoted(base, pivot, turn, final_pos);
  // The body point at the pivot lands on final_pos.
  EXPECT_LT(glm::length(handle_position(h, pose_of(pivoted, 0.0), ball) - final_pos), 1e-12);
  // Every body point at every time: p' = final_pos + turn (p - pivot).
  double worst = 0.0;
  for (double t : {0.0, 0.3, 0.77, 1.0}) {
    const Pose a = pose_of(*base, t), b = pose_of(pivoted, t);
    for (int part = 0; part < h.bodypart_count(); ++part) {
      const Vec3 local(0.03, -0.1, 0.05);
      const Vec3 pa = world_point(h, a, part, local), pb = world_point(h, b, part, local);
      worst = std::max(worst, glm::length(pb - (final_pos + turn * (pa - pivot))));
      if (part > 0) {
        EXPECT_EQ(a.rotations[part], b.rotations[part]);
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
  // A quarter turn about y maps the walk along +z onto +x.
  const Vec3 step = pivoted.translation(1.0) - pivoted.translation(0.0);
  EXPECT_NEAR(step.x, 1.0, 1e-12);
  EXPECT_NEAR(step.z, 0.0, 1e-12);
  EXPECT_LT(angle_between(pivoted.rotation(0, 0.3), turn * base->rotation(0, 0.3)), 1e-15);
}

TEST(ClipPivot, RejectsInvalidInput) {
  const auto base = keyframed_motion(1.0);
  EXPECT_THROW(ClipPivot(nullptr, Vec3(0), identity_quat(), Vec3(0)), Error);
  EXPECT_THROW(ClipPivot(base, Vec3(NAN, 0, 0), identity_quat(), Vec3(0)), Error);
  EXPECT_THROW(ClipPivot(base, Vec3(0), identity_quat(), Vec3(0, INFINITY, 0)), Error);
  EXPECT_THROW(ClipPivot(base, Vec3(0), Quat(2.0, 0, 0, 0), Vec3(0)), Error);
  EXPECT_THROW(ClipPivot(base, Vec3(0), Quat(NAN, 0, 0, 0), Vec3(0)), Error);
}

}  // namespace
}  // namespace shaker::test
