#include <gtest/gtest.h>

#include <vector>

#include "core/hermite.h"
#include "core/spherical_curve.h"

namespace shaker {
namespace {

TEST(Hermite, InterpolatesEndsAndTangents) {
  const double v0 = hermite(1.0, 2.0, 3.0, 3.0, 5.0, -1.0, 1.0);
  const double v1 = hermite(1.0, 2.0, 3.0, 3.0, 5.0, -1.0, 3.0);
  EXPECT_DOUBLE_EQ(v0, 2.0);
  EXPECT_DOUBLE_EQ(v1, 5.0);
  EXPECT_NEAR(hermite_derivative(1.0, 2.0, 3.0, 3.0, 5.0, -1.0, 1.0), 3.0, 1e-12);
  EXPECT_NEAR(hermite_derivative(1.0, 2.0, 3.0, 3.0, 5.0, -1.0, 3.0), -1.0, 1e-12);
}

TEST(CatmullRom, NonUniformChordSlope) {
  const std::vector<double> t = {0.0, 1.0, 3.0};
  const std::vector<double> v = {0.0, 2.0, 10.0};
  EXPECT_DOUBLE_EQ(catmull_rom_tangent<double>(t, v, 1), 10.0 / 3.0);
  EXPECT_DOUBLE_EQ(catmull_rom_tangent<double>(t, v, 0), 2.0);
  EXPECT_DOUBLE_EQ(catmull_rom_tangent<double>(t, v, 2), 4.0);
}

TEST(FindSegment, ClampsToEndSegments) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 4.0};
  EXPECT_EQ(find_segment(t, -5.0), 0u);
  EXPECT_EQ(find_segment(t, 1.0), 1u);
  EXPECT_EQ(find_segment(t, 3.9), 2u);
  EXPECT_EQ(find_segment(t, 9.0), 2u);
}

TEST(SphericalCurve, PassesThroughKeysAndStaysUnit) {
  const std::vector<double> t = {0.0, 0.5, 1.5, 2.0};
  const std::vector<Quat> q = {identity_quat(), axis_angle(Vec3(1, 0, 0), 0.8),
                               -axis_angle(Vec3(0, 1, 0), 1.1), axis_angle(Vec3(0, 0, 1), 0.3)};
  std::vector<Quat> k;
  const auto seg = spherical_controls(t, q, k);
  ASSERT_EQ(seg.size(), 3u);
  for (size_t s = 0; s < seg.size(); ++s) {
    EXPECT_NEAR(angle_between(spherical_bezier(k[s], seg[s].a, seg[s].b, k[s + 1], 0.0), q[s]), 0.0,
                1e-7);
    EXPECT_NEAR(angle_between(spherical_bezier(k[s], seg[s].a, seg[s].b, k[s + 1], 1.0), q[s + 1]),
                0.0, 1e-7);
    for (double u = 0.0; u <= 1.0; u += 0.125) {
      EXPECT_NEAR(glm::length(spherical_bezier(k[s], seg[s].a, seg[s].b, k[s + 1], u)), 1.0, 1e-9);
    }
  }
}

TEST(SphericalCurve, AngularSpeedIsContinuousAcrossKeys) {
  const std::vector<double> t = {0.0, 1.0, 2.0};
  const std::vector<Quat> q = {identity_quat(), axis_angle(Vec3(1, 0, 0), 0.5),
                               axis_angle(Vec3(1, 0, 0), 1.5)};
  std::vector<Quat> k;
  const auto seg = spherical_controls(t, q, k);
  const double h = 1e-5;
  const Quat before = spherical_bezier(k[0], seg[0].a, seg[0].b, k[1], 1.0 - h);
  const Quat after = spherical_bezier(k[1], seg[1].a, seg[1].b, k[2], h);
  const double w_before = angle_between(before, k[1]) / h;
  const double w_after = angle_between(k[1], after) / h;
  EXPECT_NEAR(w_before, w_after, 1e-3);
  EXPECT_NEAR(w_before, 0.75, 1e-3);  // chord 1.5 rad over 2 s
}

}  // namespace
}  // namespace shaker
