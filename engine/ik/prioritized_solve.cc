#include "ik/prioritized_solve.h"

#include <algorithm>
#include <cmath>

#include "ik/cholesky.h"

namespace shaker::ik {

void PrioritizedSolve::reserve(int rows, int cols, int levels) {
  if (p_.rows() != rows || p_.cols() != cols) {
    p_.resize(rows, cols);
    qrows_.resize(rows, cols);
    g_.resize(rows, rows);
    gsave_.resize(rows, rows);
    res2_.resize(rows);
    proj_.resize(rows, rows);
    aq_.resize(std::max(rows, 1), rows);
    res_.resize(rows);
    z_.resize(rows);
  }
  done_.resize(levels);
  width_.resize(levels);
}

void PrioritizedSolve::project(Eigen::Ref<RowMatrix> x, int rows) {
  for (int d = 0; d < done_count_; ++d) {
    const int q0 = done_[d].first, kq = done_[d].second, wq = width_[d];
    const auto qd = qrows_.block(q0, 0, kq, wq);  // orthonormal rows
    auto t = aq_.topLeftCorner(rows, kq);
    t.noalias() = x.leftCols(wq).lazyProduct(qd.transpose());
    x.leftCols(wq).noalias() -= t.lazyProduct(qd);
  }
}

bool PrioritizedSolve::solve(const RowMatrix& a, const Eigen::VectorXd& rhs,
                             std::span<const int> level_start, int mv, int m_top,
                             const PrioritizedOptions& o, Eigen::Ref<Eigen::VectorXd> y,
                             Eigen::Ref<Eigen::VectorXd> y_top) {
  bool relaxed = false;
  const double radius = o.trust_radius;
  y.setZero();
  done_count_ = 0;
  for (size_t lv = 0; lv + 1 < level_start.size(); ++lv) {
    const int r0 = level_start[lv], kl = level_start[lv + 1] - r0;
    if (lv == 1) y_top = y;
    if (kl == 0 || mv == 0) continue;
    const auto al = a.block(r0, 0, kl, mv);
    auto res = res_.head(kl);
    res.noalias() = rhs.segment(r0, kl) - al.lazyProduct(y);
    const int width = lv == 0 ? m_top : mv;
    auto pfull = p_.block(r0, 0, kl, mv);
    pfull = al;
    project(pfull, kl);
    const auto pl = p_.block(r0, 0, kl, width);
    auto gs = gsave_.topLeftCorner(kl, kl);
    gs.noalias() = pl.lazyProduct(pl.transpose());
    const double scale = gs.diagonal().maxCoeff();
    if (!(scale > 0.0)) continue;  // nothing this level can move
    auto gl = g_.topLeftCorner(kl, kl);
    gl = gs;
    double mn, mx;
    const bool ok = cholesky(gl, kl, mn, mx);
    const double ratio = ok ? mn / mx : 0.0;
    // The projector's factor: G itself when well-conditioned.
    auto lp = proj_.block(r0, r0, kl, kl);
    if (ok && ratio > 1e-10) {
      lp = gl;
    } else {
      lp = gs;
      lp.diagonal().array() += 1e-10 * scale;
      cholesky(lp, kl, mn, mx);
    }
    // Orthonormal rows spanning this level: Q = L^-1 P (Q Q^T = I).
    for (int i = 0; i < kl; ++i) {
      auto qi = qrows_.row(r0 + i).head(width);
      qi = pl.row(i);
      for (int p = 0; p < i; ++p) qi -= lp(i, p) * qrows_.row(r0 + p).head(width);
      qi /= lp(i, i);
    }
    width_[done_count_] = width;
    done_[done_count_++] = {r0, kl};
    double mu = 0.0;
    if (ratio < o.relax_ratio) {
      // Near-singular (the pivot ratio bounds the condition number from below): damp this
      // level only.
      mu = o.damping * scale * (1.0 - ratio / o.relax_ratio);
      relaxed = true;
    }
    auto z = z_.head(kl);
    auto solve_damped = [&](double m2) {
      gl = gs;
      gl.diagonal().array() += m2;
      double a, b;
      cholesky(gl, kl, a, b);
      z = res;
      cholesky_solve(gl, kl, z);
    };
    if (mu > 0.0 || !ok) {
      solve_damped(mu);
    } else {
      z = res;
      cholesky_solve(gl, kl, z);
    }
    if (lv > 0 && radius > 0.0) {
      // Goals move at most `radius` in the mass-weighted metric (|y| = |q̇|_M) per
      // sub-problem: find the damping mu with |y(mu)| = radius by Newton's method on 1/|y|
      // (Moré & Sorensen), so a goal that is far, or nearly singular, is approached along a
      // well-conditioned path instead of a huge thrashing step.
      auto ynorm = [&] { return std::sqrt(std::max(0.0, z.dot(gs * z))); };
      double yn = ynorm();
      if (yn > radius) {
        relaxed = true;
        for (int it = 0; it < 8 && std::fabs(yn - radius) > 0.05 * radius; ++it) {
          auto wv = res2_.head(kl);
          wv = z;
          cholesky_solve(gl, kl, wv);
          const double dphi = z.dot(gs * wv) / (yn * yn * yn);
          if (!(dphi > 0.0)) break;
          mu = std::max(0.0, mu - (1.0 / yn - 1.0 / radius) / dphi);
          solve_damped(mu);
          yn = ynorm();
        }
      }
    }
    y.head(width).noalias() += pl.transpose().lazyProduct(z);
  }
  if (level_start.size() <= 2) y_top = y;
  return relaxed;
}

}  // namespace shaker::ik
