// The level-by-level solve (ik/prioritized_solve.h) on hand-made levels: exactly zero rows (a
// floor corner above its margin writes none) are left out of the Gram matrix but still make
// the level damped, as the failed factorisation they cause always did.
#include "ik/prioritized_solve.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace shaker::ik {
namespace {

// The damped minimum-norm solution y = P^T (P P^T + mu I)^-1 r of one level.
Eigen::VectorXd damped(const Eigen::MatrixXd& p, const Eigen::VectorXd& r, double mu) {
  Eigen::MatrixXd g = p * p.transpose();
  g.diagonal().array() += mu;
  return p.transpose() * g.ldlt().solve(r);
}

struct Problem {
  RowMatrix a;
  Eigen::VectorXd rhs;
  std::vector<int> level_start;
};

// Three independent rows over 5 columns with two exactly zero rows between them (one with a
// non-zero right-hand side, as a row on held DOFs can have), then a one-row goal level.
Problem with_zero_rows() {
  Problem p;
  p.a = RowMatrix::Zero(6, 5);
  p.a.row(0) << 1.0, 0.5, 0.0, 0.0, 0.2;
  p.a.row(2) << 0.0, 1.0, 0.3, 0.0, 0.0;
  p.a.row(4) << 0.0, 0.0, 0.0, 1.0, 0.7;
  p.a.row(5) << 0.4, 0.4, 0.4, 0.4, 0.4;
  p.rhs.resize(6);
  p.rhs << 0.01, 0.0, -0.02, 0.5, 0.03, 0.1;
  p.level_start = {0, 5, 6};
  return p;
}

TEST(PrioritizedSolve, ZeroRowsDampTheLevelAndAddNothing) {
  const Problem p = with_zero_rows();
  PrioritizedSolve solve;
  solve.reserve(6, 5, 2);
  Eigen::VectorXd y(5), y_top(5);
  const bool relaxed = solve.solve(p.a, p.rhs, p.level_start, 5, 5, {}, y, y_top);
  EXPECT_TRUE(relaxed);
  // The top level alone: the damped solution of its three non-zero rows, mu = 1e-3 of the
  // largest diagonal entry of their Gram matrix.
  Eigen::MatrixXd top(3, 5);
  top << p.a.row(0), p.a.row(2), p.a.row(4);
  const Eigen::Vector3d r(p.rhs(0), p.rhs(2), p.rhs(4));
  const double mu = 1e-3 * (top * top.transpose()).diagonal().maxCoeff();
  const Eigen::VectorXd expected = damped(top, r, mu);
  for (int c = 0; c < 5; ++c) EXPECT_NEAR(y_top(c), expected(c), 1e-12) << c;
  // Damped, not exact: each row falls short of its target by 0.01-1 % (mu over its pivot).
  for (int i : {0, 2, 4}) {
    const double miss = std::fabs(p.a.row(i).dot(y_top) - p.rhs(i));
    EXPECT_GT(miss, 1e-4 * std::fabs(p.rhs(i))) << i;
    EXPECT_LT(miss, 1e-2 * std::fabs(p.rhs(i))) << i;
  }
  // The goal level moves only in the top level's null space: the top rows' values stay.
  for (int i : {0, 2, 4}) EXPECT_NEAR(p.a.row(i).dot(y - y_top), 0.0, 1e-9) << i;
  EXPECT_GT((y - y_top).norm(), 1e-3);
  for (int c = 0; c < 5; ++c) EXPECT_TRUE(std::isfinite(y(c)));
}

TEST(PrioritizedSolve, WithoutZeroRowsAWellConditionedLevelIsExact) {
  Problem p = with_zero_rows();
  RowMatrix a(4, 5);
  a << p.a.row(0), p.a.row(2), p.a.row(4), p.a.row(5);
  Eigen::VectorXd rhs(4);
  rhs << p.rhs(0), p.rhs(2), p.rhs(4), p.rhs(5);
  PrioritizedSolve solve;
  solve.reserve(4, 5, 2);
  Eigen::VectorXd y(5), y_top(5);
  const std::vector<int> levels = {0, 3, 4};
  EXPECT_FALSE(solve.solve(a, rhs, levels, 5, 5, {}, y, y_top));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.row(i).dot(y), rhs(i), 1e-12) << i;
  EXPECT_NEAR(a.row(3).dot(y), rhs(3), 1e-12);
}

}  // namespace
}  // namespace shaker::ik
