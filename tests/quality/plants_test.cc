// Foot skate and floating plants on hand-made motions.
#include <gtest/gtest.h>

#include <cmath>

#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

TEST(QualitySkate, FootSliding3MmPerFrameSkates3Mm) {
  // (1.8, 2.4) mm per frame on the floor: 3 mm of horizontal travel per planted frame.
  const MotionFrames m = sliding(20, Vec3(0.0018, 0.0, 0.0024));
  const Metrics r = measure(m, {{"L_Foot.heel", 0, 19}, {"L_Foot.ball", 0, 19}});
  EXPECT_NEAR(r.skate_mm, 3.0, 1e-9);
  EXPECT_NEAR(r.skate_p95_mm, 3.0, 1e-9);
  EXPECT_EQ(r.frames, 20);
}

TEST(QualitySkate, CountsOnlyStepsInsideOnePlantAndIgnoresHeight) {
  // Frames 0..9 slide 3 mm per frame, 10..19 stand still while rising 1 mm per frame; the step
  // from 9 to 10 joins two plants and is not a planted step. 9 steps of 3 mm, 9 of 0 mm.
  std::vector<Pose> poses;
  for (int f = 0; f < 10; ++f) poses.push_back(moved(Vec3(0.003 * f, 0.0, 0.0)));
  for (int f = 10; f < 20; ++f) poses.push_back(moved(Vec3(0.5, 0.001 * (f - 10), 0.0)));
  const Metrics r = measure(motion_of(poses), {{"R_Foot.heel", 0, 9}, {"R_Foot.heel", 10, 19}});
  EXPECT_NEAR(r.skate_mm, 1.5, 1e-9);
  // The nearest rank: index round(0.95 * 17) = 16 of the 18 sorted steps, a 3 mm one.
  EXPECT_NEAR(r.skate_p95_mm, 3.0, 1e-9);
}

TEST(QualitySkate, Percentile95OfUnevenSteps) {
  // 20 planted steps: 19 of 1 mm and one of 21 mm (mean 2 mm); the 95th percentile by nearest
  // rank (index round(0.95 * 19) = 18 of the sorted steps) is still 1 mm.
  std::vector<Pose> poses{rest()};
  double x = 0.0;
  for (int f = 1; f <= 20; ++f) {
    x += f == 7 ? 0.021 : 0.001;
    poses.push_back(moved(Vec3(x, 0.0, 0.0)));
  }
  const Metrics r = measure(motion_of(poses), {{"L_Foot.ball", 0, 20}});
  EXPECT_NEAR(r.skate_mm, 2.0, 1e-9);
  EXPECT_NEAR(r.skate_p95_mm, 1.0, 1e-9);
}

TEST(QualitySkate, NoPlantsOrSingleFramePlantsGiveZero) {
  const MotionFrames m = sliding(5, Vec3(0.01, 0.0, 0.0));
  EXPECT_EQ(measure(m).skate_mm, 0.0);
  const Metrics r = measure(m, {{"L_Foot.heel", 2, 2}});
  EXPECT_EQ(r.skate_mm, 0.0);
  EXPECT_EQ(r.skate_p95_mm, 0.0);
}

TEST(QualityFloat, PlantLifted8MmMidPlantFloats8Mm) {
  std::vector<Pose> poses(10, rest());
  poses[5] = moved(Vec3(0.0, 0.008, 0.0));
  // The heel handle sits 20 mm above the floor at rest: measured from there, not from y = 0.
  EXPECT_NEAR(handle_at(rest(), "L_Foot.heel").y, 0.02, 1e-12);
  const Metrics r = measure(motion_of(poses), {{"L_Foot.heel", 0, 9}});
  EXPECT_NEAR(r.float_mm, 8.0, 1e-9);
}

TEST(QualityFloat, ARestingFootDoesNotFloatAndUnplantedFramesDoNotCount) {
  std::vector<Pose> poses(10, rest());
  poses[8] = moved(Vec3(0.0, 0.05, 0.0));  // after the plant
  const Metrics r = measure(motion_of(poses), {{"L_Foot.heel", 0, 4}, {"R_Foot.ball", 0, 4}});
  EXPECT_NEAR(r.float_mm, 0.0, 1e-9);
  EXPECT_NEAR(r.penetration_mm, 0.0, 1e-9);
}

TEST(QualityFloat, HeightIsMeasuredFromTheGivenFloor) {
  std::vector<Pose> poses(4, moved(Vec3(0.0, 0.25, 0.0)));
  poses[2] = moved(Vec3(0.0, 0.253, 0.0));
  MetricOptions o;
  o.floor_height = 0.25;
  const Metrics r = measure(motion_of(poses), {{"R_Foot.heel", 0, 3}}, {}, o);
  EXPECT_NEAR(r.float_mm, 3.0, 1e-9);
  EXPECT_NEAR(r.penetration_mm, 0.0, 1e-9);
}

TEST(QualityFloat, ABallPlantedWithTheHeelRaisedDoesNotFloat) {
  // Toe-lock: the foot pitched 30 degrees about its ball, heel up. Only the ball is planted, and
  // the ball handle (the toe joint centre) stays 20 mm above the floor.
  Pose p = rest();
  p.rotations[kLFoot] = axis_angle(Vec3(1, 0, 0), 30.0 * kDegToRad);
  const Vec3 drop = handle_at(p, "L_Foot.ball") - handle_at(rest(), "L_Foot.ball");
  p.rotations[kRFoot] = p.rotations[kLFoot];
  p.root -= Vec3(0.0, drop.y, 0.0);
  const Metrics r = measure(motion_of({p, p}), {{"L_Foot.ball", 0, 1}, {"R_Foot.ball", 0, 1}});
  EXPECT_NEAR(r.float_mm, 0.0, 1e-9);
  EXPECT_GT(handle_at(p, "L_Foot.heel").y, 0.05);
}

TEST(QualityFloat, APlantOnARaisedSurfaceIsMeasuredFromThatSurface) {
  // Standing on a 0.3 m platform (a jump's landing), one frame lifted 4 mm: the plant's surface
  // says where its rest height is measured from, so it floats 4 mm, not 304 mm.
  std::vector<Pose> poses(6, moved(Vec3(0.0, 0.3, 0.0)));
  poses[3] = moved(Vec3(0.0, 0.304, 0.0));
  quality::Plant on_platform{"L_Foot.heel", 0, 5};
  on_platform.surface = 0.3;
  EXPECT_NEAR(measure(motion_of(poses), {on_platform}).float_mm, 4.0, 1e-9);
  EXPECT_NEAR(measure(motion_of(poses), {{"L_Foot.heel", 0, 5}}).float_mm, 304.0, 1e-9);
}

TEST(QualityFloat, ASurfaceThatIsNotFiniteIsRefused) {
  quality::Plant p{"L_Foot.heel", 0, 1};
  p.surface = std::nan("");
  EXPECT_THROW(measure(motion_of({rest(), rest()}), {p}), Error);
}

}  // namespace
}  // namespace shaker::quality::test
