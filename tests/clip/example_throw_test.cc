// The ten-layer throw-like expression of the benchmarks: every operator working together.
#include "fixtures/example_throw.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "fixtures/allocation_counter.h"

namespace shaker::test {
namespace {

TEST(ExampleThrow, EvaluationAllocatesNothing) {
  const auto bases = make_example_throw_bases(H());
  const ClipPtr expr = make_example_throw(bases);
  Pose p;
  const long before = allocation_count();
  for (int i = 0; i <= 1000; ++i) {
    const double t = -0.1 + 1.6 * i / 1000.0;
    expr->pose(t, p);
    (void)expr->rotation(kRHand, t);
    (void)expr->translation(t);
    (void)expr->angular_velocity(kLBicep, t);
  }
  EXPECT_EQ(allocation_count() - before, 0);
  // The counter works: building allocates.
  const ClipPtr again = make_example_throw(bases);
  EXPECT_GT(allocation_count() - before, 10);
}

TEST(ExampleThrow, EvaluatesAContinuousFullPoseEverywhere) {
  const auto bases = make_example_throw_bases(H());
  const ClipPtr expr = make_example_throw(bases);
  const TimeInterval iv = expr->interval();
  EXPECT_NEAR(iv.start, 0.0, 1e-12);
  EXPECT_NEAR(iv.end, 1.45, 1e-12);  // 1.6 s dilated by the last time-warp
  Pose prev = pose_of(*expr, iv.start);
  double worst_step = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    const double t = iv.start + iv.duration() * i / 2000.0;
    ASSERT_TRUE(expr->full_complement(t));
    const Pose p = pose_of(*expr, t);
    for (int b = 0; b < H().bodypart_count(); ++b) {
      ASSERT_TRUE(is_finite(p.rotations[b]));
      ASSERT_NEAR(glm::length(p.rotations[b]), 1.0, 1e-12);
    }
    worst_step = std::max(worst_step, pose_distance(p, prev));
    prev = p;
  }
  // 0.7 ms steps: a continuous motion moves well under 0.02 rad (or m) per step.
  EXPECT_LT(worst_step, 0.02);
  EXPECT_GT(worst_step, 1e-4);
}

}  // namespace
}  // namespace shaker::test
