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

// A 3 x 2 x 3 lattice in the foot-shuffle's units (metres, metres, degrees), in scrambled order.
std::vector<Vec3> shuffle_lattice() {
  std::vector<Vec3> out;
  for (double t : {60.0, -60.0, 0.0}) {
    for (double z : {0.5, -0.5}) {
      for (double x : {0.0, -0.5, 0.5}) out.push_back({x, z, t});
    }
  }
  return out;
}

TEST(LatticeWeights, ReproducesLinearFunctionsExactly) {
  const std::vector<Vec3> lattice = shuffle_lattice();
  for (const Vec3& q : {Vec3(0.1, 0.2, 15.0), Vec3(-0.37, -0.5, -60.0), Vec3(0.5, 0.0, 33.3)}) {
    const std::vector<MotionWeight> w = lattice_weights(lattice, q);
    EXPECT_LE(w.size(), 8u);
    EXPECT_NEAR(total(w), 1.0, 1e-12);
    Vec3 mean(0.0);
    for (size_t i = 0; i < w.size(); ++i) {
      EXPECT_GT(w[i].weight, 0.0);
      if (i > 0) {
        EXPECT_GE(w[i - 1].weight, w[i].weight);
      }
      mean += w[i].weight * lattice[size_t(w[i].index)];
    }
    EXPECT_NEAR(glm::length(mean - q), 0.0, 1e-12);
  }
}

TEST(LatticeWeights, ALatticePointIsItselfAndTheQueryIsClampedToTheBox) {
  const std::vector<Vec3> lattice = shuffle_lattice();
  const std::vector<MotionWeight> w = lattice_weights(lattice, {-0.5, 0.5, 0.0});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(lattice[size_t(w[0].index)], Vec3(-0.5, 0.5, 0.0));
  EXPECT_EQ(w[0].weight, 1.0);
  const std::vector<MotionWeight> beyond = lattice_weights(lattice, {2.0, 0.5, 90.0});
  ASSERT_EQ(beyond.size(), 1u);
  EXPECT_EQ(lattice[size_t(beyond[0].index)], Vec3(0.5, 0.5, 60.0));
  // An axis with one value (peer's lattice of angles has z = 0) is ignored.
  const std::vector<Vec3> plane = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<MotionWeight> p = lattice_weights(plane, {0.25, 0.5, 3.0});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(p[0].weight, 0.375, 1e-15);  // (1 - 0.25) * 0.5, the two x = 0 corners first
  EXPECT_EQ(p[0].index, 0);
  EXPECT_EQ(p[1].index, 2);
}

TEST(LatticeWeights, InvalidInputs) {
  EXPECT_THROW(lattice_weights({}, {0, 0, 0}), Error);
  EXPECT_THROW(lattice_weights(kLattice, {std::nan(""), 0, 0}), Error);
  const std::vector<Vec3> bad = {{0, 0, 0}, {INFINITY, 0, 0}};
  EXPECT_THROW(lattice_weights(bad, {1, 0, 0}), Error);
  std::vector<Vec3> incomplete = shuffle_lattice();
  incomplete.erase(incomplete.begin() + 4);  // (-0.5, -0.5, 60)
  try {
    lattice_weights(incomplete, {-0.4, -0.4, 50.0});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "lattice weights: no sample at -0.5,-0.5,60 (an incomplete lattice)");
  }
}

}  // namespace
}  // namespace shaker::motion
