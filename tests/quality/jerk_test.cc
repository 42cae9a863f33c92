// Jerk: the 95th percentile of every handle's third derivative at 30 fps.
#include <gtest/gtest.h>

#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

// The rest pose translated along +x by x(t) at `fps` over `seconds`.
template <typename F>
MotionFrames translated(F x, double fps, double seconds) {
  std::vector<Pose> poses;
  for (int f = 0; f <= int(seconds * fps + 1e-9); ++f)
    poses.push_back(moved(Vec3(x(f / fps), 0.0, 0.0)));
  return motion_of(std::move(poses), fps);
}

TEST(QualityJerk, SteadyAndUniformlyAcceleratingMotionsHaveNone) {
  EXPECT_NEAR(measure(translated([](double t) { return 0.4 * t; }, 30.0, 2.0)).jerk_p95, 0.0, 1e-6);
  EXPECT_NEAR(measure(translated([](double t) { return 2.0 * t * t; }, 30.0, 2.0)).jerk_p95, 0.0,
              1e-6);
}

TEST(QualityJerk, ACubicHasTheJerkOfItsThirdDerivative) {
  // x = 0.5 t^3: x''' = 3 m/s^3 at every handle, every instant.
  EXPECT_NEAR(measure(translated([](double t) { return 0.5 * t * t * t; }, 30.0, 2.0)).jerk_p95,
              3.0, 1e-6);
}

TEST(QualityJerk, IsMeasuredAt30FpsWhateverTheMotionsRate) {
  // The same cubic at 120 fps, differenced at 30 fps: the same 3 m/s^3, not 64 times a noise.
  EXPECT_NEAR(measure(translated([](double t) { return 0.5 * t * t * t; }, 120.0, 2.0)).jerk_p95,
              3.0, 1e-3);
}

TEST(QualityJerk, AOneFrameSpikeAt30FpsReadsAsItsThirdDifference) {
  // A 10 mm sideways spike at frame 30 of 61 still frames: of each handle's 58 third
  // differences two are 30 mm, two 10 mm and 54 zero; the 95th percentile (nearest rank, the
  // 56th of 58) is a 10 mm difference: 0.01 m * 30^3 = 270 m/s^3.
  std::vector<Pose> poses(61, rest());
  poses[30].root.z += 0.01;
  EXPECT_NEAR(measure(motion_of(poses)).jerk_p95, 270.0, 1e-6);
}

TEST(QualityJerk, AMotionShorterThanFourSamplesHasNone) {
  std::vector<Pose> poses = {rest(), moved(Vec3(0.1, 0, 0)), rest()};
  EXPECT_EQ(measure(motion_of(poses)).jerk_p95, 0.0);
}

}  // namespace
}  // namespace shaker::quality::test
