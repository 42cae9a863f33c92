#include "core/math.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shaker {
namespace {

TEST(QuatExp, ZeroIsIdentity) {
  const Quat q = quat_exp(Vec3(0.0));
  EXPECT_DOUBLE_EQ(q.w, 1.0);
  EXPECT_DOUBLE_EQ(q.x, 0.0);
}

TEST(QuatExp, QuarterTurnAboutY) {
  const Quat q = quat_exp(Vec3(0, kPi / 2, 0));
  const Vec3 z = q * Vec3(0, 0, 1);
  EXPECT_NEAR(z.x, 1.0, 1e-12);  // +Z turns to +X about +Y (right-hand rule)
  EXPECT_NEAR(z.z, 0.0, 1e-12);
}

TEST(QuatLog, RoundTripsIncludingTinyAngles) {
  for (const Vec3 v : {Vec3(0.3, -1.2, 0.7), Vec3(1e-9, 2e-9, -1e-9), Vec3(0, 0, 3.0)}) {
    const Vec3 w = quat_log(quat_exp(v));
    EXPECT_NEAR(glm::length(w - v), 0.0, 1e-12) << v.x << " " << v.y << " " << v.z;
  }
}

TEST(QuatLog, ChoosesTheShortRotation) {
  // exp of 1.5 pi about x equals a -0.5 pi rotation.
  const Vec3 w = quat_log(quat_exp(Vec3(1.5 * kPi, 0, 0)));
  EXPECT_NEAR(w.x, -0.5 * kPi, 1e-12);
}

TEST(Slerp, EndpointsAndMidpoint) {
  const Quat a = identity_quat(), b = axis_angle(Vec3(0, 0, 1), 1.0);
  EXPECT_NEAR(angle_between(slerp(a, b, 0.0), a), 0.0, 1e-12);
  EXPECT_NEAR(angle_between(slerp(a, b, 1.0), b), 0.0, 1e-7);
  EXPECT_NEAR(rotation_angle(slerp(a, b, 0.5)), 0.5, 1e-12);
}

TEST(Slerp, TakesTheShortPathAcrossHemispheres) {
  const Quat a = identity_quat(), b = -axis_angle(Vec3(1, 0, 0), 0.4);
  EXPECT_NEAR(rotation_angle(slerp(a, b, 0.5)), 0.2, 1e-12);
}

TEST(Transform, ComposesParentThenChild) {
  const Transform parent{Vec3(1, 0, 0), axis_angle(Vec3(0, 1, 0), kPi / 2)};
  const Transform child{Vec3(0, 0, 1), identity_quat()};
  const Vec3 p = (parent * child).apply(Vec3(0.0));
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.z, 0.0, 1e-12);
}

}  // namespace
}  // namespace shaker
