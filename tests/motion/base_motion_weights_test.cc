#include "motion/base_motion_weights.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace shaker::motion {
namespace {

const std::vector<Vec3> kLattice = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};

double total(const std::vector<MotionWeight>& w) {
  double s = 0.0;
  for (const MotionWeight& x : w) s += x.weight;
  return s;
}

TEST(ScatteredWeights, ASampleReproducesItselfExactly) {
  for (size_t i = 0; i < kLattice.size(); ++i) {
    const std::vector<MotionWeight> w = scattered_weights(kLattice, kLattice[i]);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].index, int(i));
    EXPECT_EQ(w[0].weight, 1.0);
  }
}

TEST(ScatteredWeights, ConvexAndLocal) {
  const std::vector<MotionWeight> w = scattered_weights(kLattice, {0.3, 0.2, 0.1});
  EXPECT_NEAR(total(w), 1.0, 1e-15);
  EXPECT_LE(w.size(), 4u);
  for (const MotionWeight& x : w) EXPECT_GT(x.weight, 0.0);
  EXPECT_EQ(w.front().index, 0);  // the nearest sample weighs most
  for (size_t i = 1; i < w.size(); ++i) EXPECT_LE(w[i].weight, w[i - 1].weight);
}

TEST(ScatteredWeights, MidpointSplitsEvenlyBetweenTwoSamples) {
  const std::vector<Vec3> two = {{0, 0, 0}, {2, 0, 0}};
  const std::vector<MotionWeight> w = scattered_weights(two, {1, 0, 0});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0].weight, 0.5, 1e-15);
  EXPECT_NEAR(w[1].weight, 0.5, 1e-15);
}

TEST(ScatteredWeights, ContinuousInTheQuery) {
  // Along a line through the lattice the weight of each sample changes by little per small step.
  std::vector<double> previous(kLattice.size(), 0.0);
  for (int i = 0; i <= 1000; ++i) {
    const Vec3 q(0.1 + 0.8 * i / 1000.0, 0.37, 0.61);
    std::vector<double> now(kLattice.size(), 0.0);
    for (const MotionWeight& w : scattered_weights(kLattice, q)) now[w.index] = w.weight;
    if (i > 0) {
      for (size_t k = 0; k < now.size(); ++k) EXPECT_LT(std::abs(now[k] - previous[k]), 0.02);
    }
    previous = now;
  }
}

TEST(ScatteredWeights, InvalidInputs) {
  EXPECT_THROW(scattered_weights({}, {0, 0, 0}), Error);
  EXPECT_THROW(scattered_weights(kLattice, {0, 0, 0}, 0), Error);
  EXPECT_THROW(scattered_weights(kLattice, {std::nan(""), 0, 0}), Error);
  const std::vector<Vec3> bad = {{0, 0, 0}, {INFINITY, 0, 0}};
  EXPECT_THROW(scattered_weights(bad, {1, 0, 0}), Error);
}

}  // namespace
}  // namespace shaker::motion
