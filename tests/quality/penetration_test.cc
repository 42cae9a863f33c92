// Penetration: the deepest point of any bodypart's solid below the floor, from its geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

TEST(QualityPenetration, RestPoseTouchesTheFloorWithoutPenetrating) {
  const Metrics r = measure(motion_of({rest()}));
  EXPECT_NEAR(r.penetration_mm, 0.0, 1e-9);
}

TEST(QualityPenetration, SunkHeel12MmBelowTheFloor) {
  // The left foot pitched toes-up by 20 degrees about its joint: the heel's lower corners of
  // the Foot box, local (+-0.045, -0.07, -0.05), go lowest. The root is lowered so that they
  // sit exactly 12 mm below the floor; the right sole stays above them.
  const double theta = -20.0 * kDegToRad;
  const Quat pitch = axis_angle(Vec3(1, 0, 0), theta);
  const Vec3 corner = pitch * Vec3(0.045, -0.07, -0.05);
  EXPECT_NEAR(corner.y, -0.07 * std::cos(theta) + 0.05 * std::sin(theta), 1e-15);
  Pose p = rest();
  p.rotations[kLFoot] = pitch;
  const double ankle = 0.07;  // the Foot joint's height at rest
  p.root.y -= ankle + corner.y + 0.012;
  const Metrics r = measure(motion_of({rest(), p, rest()}));
  EXPECT_NEAR(r.penetration_mm, 12.0, 1e-9);
}

TEST(QualityPenetration, AFootPlantedOnAPlatformSinking7MmIntoItPenetrates7Mm) {
  // On a 0.4 m platform the whole body is above the floor; a planted foot whose sole is 7 mm
  // below the platform's top penetrates it by 7 mm (the frames it is planted on only).
  std::vector<Pose> poses(5, moved(Vec3(0.0, 0.4, 0.0)));
  poses[2] = moved(Vec3(0.0, 0.393, 0.0));
  poses[4] = moved(Vec3(0.0, 0.38, 0.0));  // no longer planted: not measured against it
  Plant on_platform{"R_Foot.ball", 0, 3};
  on_platform.surface = 0.4;
  EXPECT_NEAR(measure(motion_of(poses), {on_platform}).penetration_mm, 7.0, 1e-9);
  EXPECT_NEAR(measure(motion_of(poses)).penetration_mm, 0.0, 1e-9);
}

TEST(QualityPenetration, HeadFirstTheHeadEllipsoidReachesItsExactLowestPoint) {
  // Upside down (the root turned 180 degrees about z), the neck pitched by a: the Head
  // ellipsoid (semi-axes 0.085, 0.115, 0.1) is the lowest solid, its lowest point at
  // centre.y - sqrt((0.115 cos a)^2 + (0.1 sin a)^2). The root is lowered so that point sits
  // 7 mm below the floor.
  const double a = 40.0 * kDegToRad;
  Pose p = rest();
  p.rotations[kWaist] = axis_angle(Vec3(0, 0, 1), kPi);
  p.rotations[kNeck] = axis_angle(Vec3(1, 0, 0), a);
  Transform world[kMaxBodyparts];
  world_transforms(H(), p, std::span<Transform>(world, H().bodypart_count()));
  const double centre = world[kHead].apply(H().bodypart(kHead).shape.centre).y;
  const double reach = std::sqrt(std::pow(0.115 * std::cos(a), 2) + std::pow(0.1 * std::sin(a), 2));
  p.root.y -= centre - reach + 0.007;
  const Metrics r = measure(motion_of({p}));
  EXPECT_NEAR(r.penetration_mm, 7.0, 1e-9);
}

}  // namespace
}  // namespace shaker::quality::test
