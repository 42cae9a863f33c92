#include "ik/subproblem.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "ik/cholesky.h"

namespace shaker::ik {

void Subproblem::reserve(int rows, int cols) {
  vc0_.resize(cols);
  vc1_.resize(cols);
  vu0_.resize(cols);
  vu1_.resize(cols);
  if (a_.rows() != rows || a_.cols() != cols) {
    a_.resize(rows, cols);
    yref_.resize(cols);
    rhs_.resize(rows);
  }
}

void Subproblem::set_mass(std::span<const double> mass, std::span<const double> qref) {
  col_isw_.resize(mass.size());
  col_yref_.resize(mass.size());
  for (size_t c = 0; c < mass.size(); ++c) {
    col_isw_[c] = 1.0 / std::sqrt(mass[c]);
    col_yref_[c] = mass[c] * qref[c] * col_isw_[c];
  }
}

namespace {

bool row_nonzero(const SubproblemInput& in, int r) { return in.rownz.empty() || in.rownz[r]; }

}  // namespace

void Subproblem::build(const SubproblemInput& in) {
  const int n = in.cols, k = in.rows;
  full_ = in.full != nullptr;
  // Free variables. A DOF no constraint moves stays put (its minimum-norm velocity is zero)
  // unless a reference pose pulls it; leaving it out keeps the dense solve small. The variables
  // the top level depends on come first, so that its rows (and the projections onto their null
  // space) only span the leading m_top columns.
  vars_.resize(size_t(n) + in.tangents.size());
  int mv = 0;
  m_top_ = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (int c = 0; c < n; ++c) {
      if (in.fixed[c] || in.tangent_of[c] >= 0 || (!in.any_reference && !in.colnz[c])) continue;
      if (bool(in.colnz[c] & 2) == (pass == 0)) vars_[mv++] = {c, c, 1.0, 0.0};
    }
    for (const Tangent& t : in.tangents) {
      if (bool((in.colnz[t.c0] | in.colnz[t.c1]) & 2) == (pass == 0))
        vars_[mv++] = {t.c0, t.c1, t.u0, t.u1};
    }
    if (pass == 0) m_top_ = mv;
  }
  vars_.resize(mv);
  xi_c_.assign(mv, 0.0);
  isw_.assign(mv, 0.0);
  // base = q̇0 + T ξ_c: the objective's unconstrained optimum within the active set.
  trial_.assign(in.q0dot.begin(), in.q0dot.end());
  auto jt = [&](int r, const FreeVar& v) {
    const double* row = in.jac + size_t(r) * n;
    return row[v.c0] * v.u0 + row[v.c1] * v.u1;
  };
  if (!full_) {
    const std::span<const double> mass = in.mass;
    tangent_vars_.clear();
    for (int j = 0; j < mv; ++j) {
      const FreeVar& v = vars_[j];
      vc0_[j] = v.c0;
      vc1_[j] = v.c1;
      if (v.c1 == v.c0) {
        // A single free DOF: q̇0 is zero there, so ξ_c is too, and its weight is the
        // iteration's (set_mass).
        isw_[j] = col_isw_[v.c0];
        yref_(j) = col_yref_[v.c0];
        vu0_[j] = isw_[j];
        vu1_[j] = 0.0;
        continue;
      }
      double wj = v.u0 * v.u0 * mass[v.c0], g = -v.u0 * mass[v.c0] * in.q0dot[v.c0];
      double gr = v.u0 * mass[v.c0] * in.qref[v.c0];
      wj += v.u1 * v.u1 * mass[v.c1];
      g -= v.u1 * mass[v.c1] * in.q0dot[v.c1];
      gr += v.u1 * mass[v.c1] * in.qref[v.c1];
      xi_c_[j] = g / wj;
      isw_[j] = 1.0 / std::sqrt(wj);
      yref_(j) = gr * isw_[j];
      trial_[v.c0] += v.u0 * xi_c_[j];
      trial_[v.c1] += v.u1 * xi_c_[j];
      vu0_[j] = v.u0 * isw_[j];
      vu1_[j] = v.u1 * isw_[j];
      tangent_vars_.push_back(j);
    }
    // The top level's rows vanish beyond its m_top variables.
    const int top_rows = in.top_rows;
    for (int r = 0; r < k; ++r) {
      const double* row = in.jac + size_t(r) * n;
      double* ar = &a_(r, 0);
      if (!row_nonzero(in, r)) {  // a zero row of J is a zero row of A: nothing to gather
        std::fill(ar, ar + mv, 0.0);
        continue;
      }
      const int width = r < top_rows ? m_top_ : mv;
      for (int j = 0; j < width; ++j) ar[j] = row[vc0_[j]] * vu0_[j];
      for (int j = width; j < mv; ++j) ar[j] = 0.0;
      for (int j : tangent_vars_) ar[j] += row[vc1_[j]] * vu1_[j];
    }
  } else {
    // Full: H = T^T M T = L L^T, ξ = ξ_c + L^-T y, A = J T L^-T.
    if (h_.rows() != n) {
      h_.resize(n, n);
      t_.resize(n, n);
    }
    const Eigen::MatrixXd& mfull = *in.full;
    auto tm = t_.topLeftCorner(n, mv);
    tm.setZero();
    for (int j = 0; j < mv; ++j) {
      tm(vars_[j].c0, j) = vars_[j].u0;
      tm(vars_[j].c1, j) += vars_[j].u1;
    }
    auto hm = h_.topLeftCorner(mv, mv);
    hm.noalias() = tm.transpose() * mfull * tm;
    Eigen::VectorXd e(n);
    for (int c = 0; c < n; ++c) e(c) = -in.q0dot[c];
    const Eigen::VectorXd gv = tm.transpose() * (mfull * e);
    for (int c = 0; c < n; ++c) e(c) = in.qref[c];
    yref_.head(mv) = tm.transpose() * (mfull * e);
    double mn, mx;
    if (!cholesky(hm, mv, mn, mx)) throw Error("IK solve: mass matrix is not positive definite");
    Eigen::VectorXd xc = gv;
    cholesky_solve(hm, mv, xc);
    for (int i = 0; i < mv; ++i) {  // y_ref = L^-1 T^T M q̇_ref
      double acc = yref_(i);
      for (int p = 0; p < i; ++p) acc -= hm(i, p) * yref_(p);
      yref_(i) = acc / hm(i, i);
    }
    for (int j = 0; j < mv; ++j) {
      xi_c_[j] = xc(j);
      trial_[vars_[j].c0] += vars_[j].u0 * xc(j);
      if (vars_[j].c1 >= 0) trial_[vars_[j].c1] += vars_[j].u1 * xc(j);
    }
    for (int r = 0; r < k; ++r) {
      // Row r of J T, then solve x L^T = row, i.e. L x^T = row^T (forward substitution).
      for (int j = 0; j < mv; ++j) {
        double s = jt(r, vars_[j]);
        for (int p = 0; p < j; ++p) s -= hm(j, p) * a_(r, p);
        a_(r, j) = s / hm(j, j);
      }
    }
  }
  // The base step is zero but for the columns the active limits touch.
  trial_nz_.clear();
  for (int c = 0; c < n; ++c)
    if (trial_[c] != 0.0) trial_nz_.push_back(c);
  for (int r = 0; r < k; ++r) {
    const double* row = in.jac + size_t(r) * n;
    double s = 0.0;
    if (row_nonzero(in, r))
      for (int c : trial_nz_) s += row[c] * trial_[c];
    rhs_(r) = -in.alpha * in.c[r] - s;
  }
}

void Subproblem::to_qdot(const Eigen::Ref<const Eigen::VectorXd>& yv,
                         std::vector<double>& out) const {
  const int mv = int(vars_.size());
  out.assign(trial_.begin(), trial_.end());
  if (!full_) {
    for (int j = 0; j < mv; ++j) {
      const FreeVar& v = vars_[j];
      const double dx = yv(j) * isw_[j];
      out[v.c0] += v.u0 * dx;
      if (v.c1 >= 0) out[v.c1] += v.u1 * dx;
    }
    return;
  }
  // ξ − ξ_c = L^-T y by back substitution.
  Eigen::VectorXd x = yv;
  const auto hm = h_.topLeftCorner(mv, mv);
  for (int i = mv - 1; i >= 0; --i) {
    double acc = x(i);
    for (int p = i + 1; p < mv; ++p) acc -= hm(p, i) * x(p);
    x(i) = acc / hm(i, i);
  }
  for (int j = 0; j < mv; ++j) {
    out[vars_[j].c0] += vars_[j].u0 * x(j);
    if (vars_[j].c1 >= 0) out[vars_[j].c1] += vars_[j].u1 * x(j);
  }
}

}  // namespace shaker::ik
