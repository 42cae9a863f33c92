#include "ik/cholesky.h"

#include <algorithm>
#include <cmath>

namespace shaker::ik {

bool cholesky(Eigen::Ref<Eigen::MatrixXd> g, int k, double& min_pivot, double& max_pivot) {
  min_pivot = HUGE_VAL;
  max_pivot = 0.0;
  for (int j = 0; j < k; ++j) {
    double* lj = g.col(j).data();
    double d = lj[j];
    for (int p = 0; p < j; ++p) d -= g(j, p) * g(j, p);
    min_pivot = std::min(min_pivot, d);
    max_pivot = std::max(max_pivot, d);
    if (!(d > 0.0)) return false;
    const double l = std::sqrt(d), inv = 1.0 / l;
    lj[j] = l;
    // Column j below the pivot, L(i,j) = (G(i,j) − Σ_p L(i,p) L(j,p)) / L(j,j): the sums are
    // taken a column p at a time down contiguous memory, each still in the order p = 0, 1, ...
    // (the same values as a row-at-a-time sum), with the rows' chains independent.
    double* __restrict below = lj;
    for (int p = 0; p < j; ++p) {
      const double* __restrict lp = g.col(p).data();
      const double ljp = lp[j];
      for (int i = j + 1; i < k; ++i) below[i] -= lp[i] * ljp;
    }
    for (int i = j + 1; i < k; ++i) lj[i] *= inv;
  }
  return true;
}

void cholesky_solve(const Eigen::Ref<const Eigen::MatrixXd>& l, int k,
                    Eigen::Ref<Eigen::VectorXd> b) {
  // Forward, a column at a time: each b(i) still receives its terms in the order p = 0, 1, ...
  // and then the multiplication by its pivot's reciprocal, but the rows' chains run side by side.
  double* x = b.data();
  for (int p = 0; p < k; ++p) {
    const double* __restrict lp = l.col(p).data();
    x[p] *= 1.0 / lp[p];
    const double xp = x[p];
    for (int i = p + 1; i < k; ++i) x[i] -= lp[i] * xp;
  }
  // Backward: row i's terms are column i of L, contiguous already. Each pivot's reciprocal
  // depends on L alone, so the chain pays a multiplication instead of a division.
  for (int i = k - 1; i >= 0; --i) {
    const double* li = l.col(i).data();
    const double inv = 1.0 / li[i];
    double s = x[i];
    for (int p = i + 1; p < k; ++p) s -= li[p] * x[p];
    x[i] = s * inv;
  }
}

}  // namespace shaker::ik
