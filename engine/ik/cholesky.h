// Dense Cholesky factorisation of the small symmetric systems the IK sub-problem builds (the
// Gram matrices of constraint levels, the mass matrix restricted to the free variables). The
// pivots are reported because their ratio is the solver's cheap condition estimate (4.3.6.4).
#pragma once

#include <Eigen/Core>

namespace shaker::ik {

// In-place Cholesky of the leading k×k block (lower triangle used); returns the smallest and
// largest pivot (the squared diagonal of L). A non-positive pivot stops the factorisation.
bool cholesky(Eigen::Ref<Eigen::MatrixXd> g, int k, double& min_pivot, double& max_pivot);

// Solves L L^T x = b in place, with L the leading k×k lower triangle of l.
void cholesky_solve(const Eigen::Ref<const Eigen::MatrixXd>& l, int k,
                    Eigen::Ref<Eigen::VectorXd> b);

}  // namespace shaker::ik
