// The support polygon and the frames where the centre of mass leaves it.
#include "quality/support_polygon.h"

#include <gtest/gtest.h>

#include <cmath>

#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

TEST(QualitySupportPolygon, HullIsCounterClockwiseWithoutInnerOrCollinearPoints) {
  const std::vector<FloorPoint> hull =
      convex_hull({{1, 1}, {0, 0}, {0.5, 0.5}, {1, 0}, {0, 1}, {0.5, 0}, {1, 1}, {0.2, 0.7}});
  const std::vector<FloorPoint> expected = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(hull, expected);
  EXPECT_EQ(distance_outside(hull, {0.5, 0.5}), 0.0);
  EXPECT_EQ(distance_outside(hull, {1.0, 0.5}), 0.0);  // on the boundary
  EXPECT_NEAR(distance_outside(hull, {1.5, 0.5}), 0.5, 1e-15);
  EXPECT_NEAR(distance_outside(hull, {2.0, 2.0}), std::sqrt(2.0), 1e-15);
}

TEST(QualitySupportPolygon, DegenerateHulls) {
  const std::vector<FloorPoint> line = convex_hull({{0, 0}, {2, 0}, {1, 0}});
  EXPECT_EQ(line.size(), 2u);
  EXPECT_EQ(distance_outside(line, {1.0, 0.0}), 0.0);
  EXPECT_NEAR(distance_outside(line, {1.0, 0.3}), 0.3, 1e-15);
  EXPECT_NEAR(distance_outside(line, {3.0, 0.0}), 1.0, 1e-15);
  const std::vector<FloorPoint> one = convex_hull({{1, 1}, {1, 1}});
  EXPECT_EQ(one.size(), 1u);
  EXPECT_NEAR(distance_outside(one, {1.0, 1.5}), 0.5, 1e-15);
  EXPECT_TRUE(std::isinf(distance_outside(convex_hull({}), {0.0, 0.0})));
}

// The rest pose turned by `degrees` about `axis` through `pivot`: the whole body leaning.
Pose leaning(const Vec3& axis, double degrees, const Vec3& pivot) {
  const Quat q = axis_angle(axis, degrees * kDegToRad);
  Pose p = rest();
  p.rotations[kWaist] = q;
  p.root = pivot + q * (rest().root - pivot);
  return p;
}

// Leaning forward about the line through both balls, which stay where they are at rest.
Pose leaning_forward(double degrees) {
  const Vec3 ball = handle_at(rest(), "L_Foot.ball");
  return leaning(Vec3(1, 0, 0), degrees, Vec3(0.0, ball.y, ball.z));
}

const std::vector<Plant> kBothFeet = {
    {"L_Foot.heel", 0, 0}, {"L_Foot.ball", 0, 0}, {"R_Foot.heel", 0, 0}, {"R_Foot.ball", 0, 0}};

TEST(QualityCom, CountsFramesWithBothFeetPlantedAndTheComOutside) {
  // Frames 0..4 stand at rest (the CoM 3 mm in front of the ankles, inside the soles, which
  // span z = -0.05..0.14 and x = +-0.135); frames 5..9 lean 20 degrees forward (the CoM
  // 0.35 m in front of the ankles, 0.21 m beyond the balls); frames 10..14 lean the same with only
  // the left foot planted.
  EXPECT_NEAR(centre_of_mass(H(), rest()).z, 0.0026, 1e-4);
  EXPECT_GT(centre_of_mass(H(), leaning_forward(20.0)).z, 0.35);
  std::vector<Pose> poses(5, rest());
  for (int f = 5; f < 15; ++f) poses.push_back(leaning_forward(20.0));
  const std::vector<Plant> plants = {
      {"L_Foot.heel", 0, 14}, {"L_Foot.ball", 0, 14}, {"R_Foot.heel", 0, 9}, {"R_Foot.ball", 0, 9}};
  EXPECT_EQ(measure(motion_of(poses), plants).com_outside_frames, 5);
}

TEST(QualityCom, OnlyPlantedHandlesSupport) {
  // At rest on both balls only (heels not planted): the support is the strip along the balls'
  // line, 14 cm in front of the ankles, and the CoM is behind it. A heel and the other foot's
  // ball make a polygon across the CoM.
  const std::vector<Plant> balls = {{"L_Foot.ball", 0, 0}, {"R_Foot.ball", 0, 0}};
  EXPECT_EQ(measure(motion_of({rest()}), balls).com_outside_frames, 1);
  const std::vector<Plant> heel_and_ball = {{"L_Foot.heel", 0, 0}, {"R_Foot.ball", 0, 0}};
  EXPECT_EQ(measure(motion_of({rest()}), heel_and_ball).com_outside_frames, 0);
}

TEST(QualityCom, TheFeetAreWidenedByHalfTheirWidth) {
  // Leaning to the left about the outer edge of the left sole (x = 0.09 + 0.045, at the
  // handles' height): at 6.5 degrees the CoM is over the sole's outer half (x ~0.116, beyond
  // the handles' x = 0.09), still supported; at 9.3 degrees it has passed the edge.
  const Vec3 pivot(0.135, handle_at(rest(), "L_Foot.heel").y, 0.0);
  const Pose inside = leaning(Vec3(0, 0, 1), -6.5, pivot);
  const Pose outside = leaning(Vec3(0, 0, 1), -9.3, pivot);
  const double x_in = centre_of_mass(H(), inside).x, x_out = centre_of_mass(H(), outside).x;
  EXPECT_GT(x_in, 0.10);
  EXPECT_LT(x_in, 0.13);
  EXPECT_GT(x_out, 0.14);
  EXPECT_EQ(measure(motion_of({inside}), kBothFeet).com_outside_frames, 0);
  EXPECT_EQ(measure(motion_of({outside}), kBothFeet).com_outside_frames, 1);
}

TEST(QualityCom, OneFootPlantedNeverCounts) {
  const std::vector<Plant> left = {{"L_Foot.heel", 0, 0}, {"L_Foot.ball", 0, 0}};
  EXPECT_EQ(measure(motion_of({leaning_forward(30.0)}), left).com_outside_frames, 0);
  EXPECT_EQ(measure(motion_of({leaning_forward(30.0)})).com_outside_frames, 0);
}

}  // namespace
}  // namespace shaker::quality::test
