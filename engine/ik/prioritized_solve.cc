#include "ik/prioritized_solve.h"

#include <algorithm>
#include <cmath>

#include "ik/cholesky.h"

namespace shaker::ik {

namespace {

// Four partial sums in a fixed order: independent add chains (the rows are a few dozen long,
// so latency, not arithmetic, bounds the sum), and the same result on every run.
double dot(const double* a, const double* b, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i) s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

// x[c] += Σ_p w[p] rows[p][c] over `count` rows of `stride` and `width` columns, four rows a
// pass so that x is loaded and stored a quarter as often.
void add_rows(double* __restrict x, const double* __restrict rows, int stride,
              const double* __restrict w, int count, int width) {
  int p = 0;
  for (; p + 4 <= count; p += 4) {
    const double* r0 = rows + size_t(p) * stride;
    const double* r1 = r0 + stride;
    const double* r2 = r1 + stride;
    const double* r3 = r2 + stride;
    const double w0 = w[p], w1 = w[p + 1], w2 = w[p + 2], w3 = w[p + 3];
    for (int c = 0; c < width; ++c) x[c] += (w0 * r0[c] + w1 * r1[c]) + (w2 * r2[c] + w3 * r3[c]);
  }
  for (; p < count; ++p) {
    const double* r = rows + size_t(p) * stride;
    const double wp = w[p];
    for (int c = 0; c < width; ++c) x[c] += wp * r[c];
  }
}

// z^T G z for the symmetric kl × kl matrix g.
double quad(const Eigen::MatrixXd& g, const Eigen::VectorXd& z, int kl) {
  double s = 0.0;
  for (int i = 0; i < kl; ++i) {
    double r = 0.0;
    for (int j = 0; j < kl; ++j) r += g(i, j) * z(j);
    s += z(i) * r;
  }
  return s;
}

// Widths rounded up to whole 4-double vectors: the rows in p_ and q_ are zero beyond their
// width, so their products need no scalar remainder loops.
int padded(int width) { return (width + 3) & ~3; }

}  // namespace

void PrioritizedSolve::reserve(int rows, int cols, int levels) {
  if (cols_ != cols || int(p_.size()) != rows * padded(cols)) {
    cols_ = cols;
    stride_ = padded(cols);
    p_.assign(size_t(rows) * stride_, 0.0);
    q_.assign(size_t(rows) * stride_, 0.0);
    t_.assign(size_t(std::max(rows, 1)) * std::max(rows, 1), 0.0);
    g_.resize(rows, rows);
    gsave_.resize(rows, rows);
    lp_.resize(rows, rows);
    res_.resize(rows);
    res2_.resize(rows);
    z_.resize(rows);
    live_.resize(rows);
    zall_.resize(rows);
  }
  done_.resize(levels);
  width_.resize(levels);
  top_rows_ = -1;  // the saved top level's rows may be gone
}

bool PrioritizedSolve::top_same(const RowMatrix& a, const Eigen::VectorXd& rhs, int kl, int width,
                                const PrioritizedOptions& o, bool need_q) const {
  if (kl != top_rows_ || width != top_width_ || o.relax_ratio != top_relax_ ||
      o.damping != top_damping_ || (need_q && !top_projected_))
    return false;
  const double* in = top_in_.data();
  for (int i = 0; i < kl; ++i, in += width) {
    const double* ar = a.data() + size_t(i) * a.cols();
    if (!std::equal(ar, ar + width, in)) return false;
  }
  return std::equal(rhs.data(), rhs.data() + kl, in);
}

void PrioritizedSolve::top_save(const RowMatrix& a, const Eigen::VectorXd& rhs, int kl, int width,
                                const PrioritizedOptions& o, bool projected, bool relaxed,
                                const double* y) {
  top_in_.resize(size_t(kl) * width + kl);
  double* in = top_in_.data();
  for (int i = 0; i < kl; ++i, in += width) {
    const double* ar = a.data() + size_t(i) * a.cols();
    std::copy(ar, ar + width, in);
  }
  std::copy(rhs.data(), rhs.data() + kl, in);
  top_y_.assign(y, y + width);
  top_rows_ = kl;
  top_width_ = width;
  top_relax_ = o.relax_ratio;
  top_damping_ = o.damping;
  top_projected_ = projected;
  top_relaxed_ = relaxed;
}

void PrioritizedSolve::project_rows(double* x, int rows, bool pad) {
  const int s = stride_;
  for (int d = 0; d < done_count_; ++d) {
    const int q0 = done_[d].first, kq = done_[d].second;
    const int wq = pad ? padded(width_[d]) : width_[d];
    const double* qd = q_.data() + size_t(q0) * s;  // orthonormal rows
    for (int i = 0; i < rows; ++i) {
      double* xi = x + size_t(i) * s;
      double* t = t_.data();
      for (int p = 0; p < kq; ++p) t[p] = -dot(xi, qd + size_t(p) * s, wq);
      add_rows(xi, qd, s, t, kq, wq);
    }
  }
}

void PrioritizedSolve::project(std::span<double> x) {
  // Every level's rows span at most the solve's mv columns, so one row of x is enough.
  project_rows(x.data(), 1, false);
}

void PrioritizedSolve::build_q(const double* pl, int r0, int kl, int kn, int wp,
                               bool well_conditioned, double scale, int width) {
  // Orthonormal rows spanning the level: Q = L^-1 P (Q Q^T = I), with the factor of G itself
  // (in g_) when well-conditioned, else lightly regularised. The zero rows of P stay zero rows
  // of Q; the others are combined in row order, as if the zero rows were there with weight 0.
  const int s = stride_;
  const int* live = live_.data();
  const Eigen::MatrixXd* lf = &g_;
  if (!well_conditioned) {
    auto lp = lp_.topLeftCorner(kn, kn);
    lp = gsave_.topLeftCorner(kn, kn);
    lp.diagonal().array() += 1e-10 * scale;
    double mn, mx;
    cholesky(lp, kn, mn, mx);
    lf = &lp_;
  }
  double* ql = q_.data() + size_t(r0) * s;
  // The weights of the zero rows stay 0; those of the live rows are all rewritten per row.
  double* w = t_.data();
  std::fill(w, w + kl, 0.0);
  for (int i = 0, li = 0; i < kl; ++i) {
    double* qi = ql + size_t(i) * s;
    std::copy(pl + size_t(i) * s, pl + size_t(i) * s + wp, qi);
    if (li == kn || live[li] != i) continue;
    for (int p = 0; p < li; ++p) w[live[p]] = -(*lf)(li, p);
    add_rows(qi, ql, s, w, i, wp);
    const double inv = 1.0 / (*lf)(li, li);
    for (int c = 0; c < wp; ++c) qi[c] *= inv;
    ++li;
  }
  width_[done_count_] = width;
  done_[done_count_++] = {r0, kl};
}

bool PrioritizedSolve::solve(const RowMatrix& a, const Eigen::VectorXd& rhs,
                             std::span<const int> level_start, int mv, int m_top,
                             const PrioritizedOptions& o, Eigen::Ref<Eigen::VectorXd> y,
                             Eigen::Ref<Eigen::VectorXd> y_top) {
  bool relaxed = false;
  const double radius = o.trust_radius;
  const int s = stride_;
  y.setZero();
  bool y_zero = true;
  done_count_ = 0;
  const int levels = int(level_start.size()) - 1;
  for (int lv = 0; lv < levels; ++lv) {
    const int r0 = level_start[lv], kl = level_start[lv + 1] - r0;
    if (lv == 1) y_top = y;
    if (kl == 0 || mv == 0) continue;
    const int width = lv == 0 ? m_top : mv;
    const bool need_q = lv + 1 < levels || o.keep_null_space;
    if (lv == 0 && top_same(a, rhs, kl, width, o, need_q)) {
      // The top level as last time: its rows (P = A, Q) are still in place.
      std::copy(top_y_.begin(), top_y_.end(), y.data());
      relaxed |= top_relaxed_;
      y_zero = false;
      if (top_projected_) {
        width_[0] = width;
        done_[0] = {r0, kl};
        done_count_ = 1;
      }
      continue;
    }
    const bool relaxed_before = relaxed;
    // The residual this level leaves after the levels above, and its rows projected onto their
    // null space (the top level's rows vanish beyond m_top).
    const int wp = padded(width);
    double* pl = p_.data() + size_t(r0) * s;
    for (int i = 0; i < kl; ++i) {
      const double* ar = a.data() + size_t(r0 + i) * a.cols();
      res_(i) = y_zero ? rhs(r0 + i) : rhs(r0 + i) - dot(ar, y.data(), mv);
      std::copy(ar, ar + width, pl + size_t(i) * s);
      std::fill(pl + size_t(i) * s + width, pl + size_t(i) * s + wp, 0.0);
    }
    project_rows(pl, kl, true);
    // Exactly zero rows (a floor corner above its margin, a row on held DOFs) are left out of
    // the Gram matrix: their rows and columns of G are zero, so every other entry of its
    // factors is the same, but the first factorisation is known to fail on them (pivot 0).
    int kn = 0;
    for (int i = 0; i < kl; ++i) {
      const double* pi = pl + size_t(i) * s;
      if (std::any_of(pi, pi + wp, [](double v) { return v != 0.0; })) live_[kn++] = i;
    }
    const int* live = live_.data();
    auto gs = gsave_.topLeftCorner(kn, kn);
    for (int i = 0; i < kn; ++i) {
      for (int j = 0; j <= i; ++j) {
        gs(i, j) = dot(pl + size_t(live[i]) * s, pl + size_t(live[j]) * s, wp);
        gs(j, i) = gs(i, j);
      }
    }
    const double scale = kn > 0 ? gs.diagonal().maxCoeff() : 0.0;
    if (!(scale > 0.0)) {  // nothing this level can move
      if (lv == 0) top_save(a, rhs, kl, width, o, false, false, y.data());
      continue;
    }
    auto gl = g_.topLeftCorner(kn, kn);
    gl = gs;
    double mn = 0.0, mx = 0.0;
    const bool ok = kn == kl && cholesky(gl, kn, mn, mx);
    const double ratio = ok ? mn / mx : 0.0;
    if (need_q) build_q(pl, r0, kl, kn, wp, ok && ratio > 1e-10, scale, width);
    double mu = 0.0;
    if (ratio < o.relax_ratio) {
      // Near-singular (the pivot ratio bounds the condition number from below): damp this
      // level only.
      mu = o.damping * scale * (1.0 - ratio / o.relax_ratio);
      relaxed = true;
    }
    auto z = z_.head(kn);
    auto solve_damped = [&](double m2) {
      gl = gs;
      gl.diagonal().array() += m2;
      double a, b;
      cholesky(gl, kn, a, b);
      for (int i = 0; i < kn; ++i) z(i) = res_(live[i]);
      cholesky_solve(gl, kn, z);
    };
    if (mu > 0.0 || !ok) {
      solve_damped(mu);
    } else {
      for (int i = 0; i < kn; ++i) z(i) = res_(live[i]);
      cholesky_solve(gl, kn, z);
    }
    if (lv > 0 && radius > 0.0) {
      // Goals move at most `radius` in the mass-weighted metric (|y| = |q̇|_M) per
      // sub-problem: find the damping mu with |y(mu)| = radius by Newton's method on 1/|y|
      // (Moré & Sorensen), so a goal that is far, or nearly singular, is approached along a
      // well-conditioned path instead of a huge thrashing step.
      auto ynorm = [&] { return std::sqrt(std::max(0.0, quad(gsave_, z_, kn))); };
      double yn = ynorm();
      if (yn > radius) {
        relaxed = true;
        for (int it = 0; it < 8 && std::fabs(yn - radius) > 0.05 * radius; ++it) {
          auto wv = res2_.head(kn);
          wv = z;
          cholesky_solve(gl, kn, wv);
          double zgw = 0.0;
          for (int i = 0; i < kn; ++i) zgw += z(i) * gs.row(i).dot(wv);
          const double dphi = zgw / (yn * yn * yn);
          if (!(dphi > 0.0)) break;
          mu = std::max(0.0, mu - (1.0 / yn - 1.0 / radius) / dphi);
          solve_damped(mu);
          yn = ynorm();
        }
      }
    }
    // y += Σ z_i P_i over every row of the level in order (the zero rows add nothing), so the
    // sums group as they always have.
    std::fill(zall_.begin(), zall_.begin() + kl, 0.0);
    for (int i = 0; i < kn; ++i) zall_[live[i]] = z(i);
    add_rows(y.data(), pl, s, zall_.data(), kl, width);
    y_zero = false;
    if (lv == 0) top_save(a, rhs, kl, width, o, need_q, relaxed && !relaxed_before, y.data());
  }
  if (level_start.size() <= 2) y_top = y;
  return relaxed;
}

}  // namespace shaker::ik
