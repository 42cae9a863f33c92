#include "ik/cholesky.h"

#include <algorithm>
#include <cmath>

namespace shaker::ik {

bool cholesky(Eigen::Ref<Eigen::MatrixXd> g, int k, double& min_pivot, double& max_pivot) {
  min_pivot = HUGE_VAL;
  max_pivot = 0.0;
  for (int j = 0; j < k; ++j) {
    double d = g(j, j);
    for (int p = 0; p < j; ++p) d -= g(j, p) * g(j, p);
    min_pivot = std::min(min_pivot, d);
    max_pivot = std::max(max_pivot, d);
    if (!(d > 0.0)) return false;
    const double l = std::sqrt(d), inv = 1.0 / l;
    g(j, j) = l;
    for (int i = j + 1; i < k; ++i) {
      double s = g(i, j);
      for (int p = 0; p < j; ++p) s -= g(i, p) * g(j, p);
      g(i, j) = s * inv;
    }
  }
  return true;
}

void cholesky_solve(const Eigen::Ref<const Eigen::MatrixXd>& l, int k,
                    Eigen::Ref<Eigen::VectorXd> b) {
  // The substitutions are serial chains: each pivot's reciprocal depends on L alone, so it is
  // computed beside the chain, which then pays a multiplication instead of a division.
  for (int i = 0; i < k; ++i) {
    const double inv = 1.0 / l(i, i);
    double s = b(i);
    for (int p = 0; p < i; ++p) s -= l(i, p) * b(p);
    b(i) = s * inv;
  }
  for (int i = k - 1; i >= 0; --i) {
    const double inv = 1.0 / l(i, i);
    double s = b(i);
    for (int p = i + 1; p < k; ++p) s -= l(p, i) * b(p);
    b(i) = s * inv;
  }
}

}  // namespace shaker::ik
