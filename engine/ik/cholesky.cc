#include "ik/cholesky.h"

#include <algorithm>
#include <cmath>

namespace shaker::ik {

namespace {
constexpr int kMaxCholesky = 64;
}  // namespace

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
  // The reciprocal pivots first: the substitutions are serial chains, and a division in the
  // chain costs several multiplications' latency.
  double inv[kMaxCholesky];
  const bool small = k <= kMaxCholesky;
  if (small)
    for (int i = 0; i < k; ++i) inv[i] = 1.0 / l(i, i);
  auto pivot = [&](int i, double s) { return small ? s * inv[i] : s / l(i, i); };
  for (int i = 0; i < k; ++i) {
    double s = b(i);
    for (int p = 0; p < i; ++p) s -= l(i, p) * b(p);
    b(i) = pivot(i, s);
  }
  for (int i = k - 1; i >= 0; --i) {
    double s = b(i);
    for (int p = i + 1; p < k; ++p) s -= l(p, i) * b(p);
    b(i) = pivot(i, s);
  }
}

}  // namespace shaker::ik
