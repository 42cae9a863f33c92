// The prioritised minimum-norm least-squares solve of one IK sub-problem (thesis 4.3.6.2 and
// 4.3.6.4): A y = rhs with the rows grouped in priority levels, each level solved as well as it
// can be in the null space of the levels above it, so a lower-priority goal never disturbs a
// higher one (planted feet are held exactly while hands and gaze get as close as they can).
//
// Level l's rows are projected onto the null space of the levels above:
// P_l = A_l − Σ_j (A_l P_j^T) G_j^-1 P_j with G_j = P_j P_j^T (the P_j are mutually orthogonal),
// each level kept as orthonormal rows Q_j = L_j^-1 P_j (lightly regularised so a rank-deficient
// level still projects). Ill-conditioning is detected per level from the pivots of G_l's
// Cholesky factor (max/min pivot, a lower bound on the condition number like LSQR's estimate),
// and only that level is relaxed, by damping. The levels below the top move at most a trust
// radius per sub-problem.
#pragma once

#include <Eigen/Core>
#include <span>
#include <utility>
#include <vector>

namespace shaker::ik {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct PrioritizedOptions {
  double relax_ratio = 1e-4;     // min/max pivot below which a level is damped
  double damping = 1e-3;         // damping at full relaxation, relative to the largest pivot
  double trust_radius = 0.0;     // |y| bound of the levels below the top; 0: none
  bool keep_null_space = false;  // project() will be called after the solve
};

class PrioritizedSolve {
 public:
  // Room for `rows` constraint rows, `cols` unknowns and `levels` priority levels.
  void reserve(int rows, int cols, int levels);

  // Solves the leading mv columns of `a` (rows grouped by level_start, the top level depending
  // only on the first m_top columns) for y; y_top gets the top level's part of y alone.
  // Returns true if some level was relaxed (damped or trust-bounded).
  bool solve(const RowMatrix& a, const Eigen::VectorXd& rhs, std::span<const int> level_start,
             int mv, int m_top, const PrioritizedOptions& options, Eigen::Ref<Eigen::VectorXd> y,
             Eigen::Ref<Eigen::VectorXd> y_top);

  // Projects the vector x (the solve's mv unknowns) onto the null space of every level of the
  // last solve (which must have kept it).
  void project(std::span<double> x);

 private:
  // Projects `rows` rows of stride stride_ at x onto the null space of the levels done so far
  // (`pad`: rows of p_, zero up to the padded widths).
  void project_rows(double* x, int rows, bool pad);
  // The orthonormal rows Q of the level at row r0 (kl rows, kn of them in live_, padded width
  // wp), from the factor of its Gram matrix in g_ when well-conditioned.
  void build_q(const double* pl, int r0, int kl, int kn, int wp, bool well_conditioned,
               double scale, int width);

  // P (the levels' rows in the null space of those above) and Q (orthonormal rows spanning
  // each level), row-major with stride_: every product is a dot product of rows.
  std::vector<double> p_, q_, t_;
  int stride_ = 0, cols_ = -1;
  Eigen::MatrixXd g_, gsave_, lp_;
  Eigen::VectorXd res_, res2_, z_;
  // The level's rows that are not exactly zero (the Gram matrix and its factors are over
  // these), and z over every row of the level (zero at the others).
  std::vector<int> live_;
  std::vector<double> zall_;
  std::vector<std::pair<int, int>> done_;  // levels projected: (first row, rows)
  std::vector<int> width_;                 // and the columns their rows span
  int done_count_ = 0;

  // The top level of the last solve (its rows, right-hand side and options) and what it gave:
  // an active-set round that only fixes DOFs the top level does not depend on leaves all of it
  // unchanged, and the level (its Gram matrix, factor and null-space rows) is not redone.
  bool top_same(const RowMatrix& a, const Eigen::VectorXd& rhs, int kl, int width,
                const PrioritizedOptions& o, bool need_q) const;
  void top_save(const RowMatrix& a, const Eigen::VectorXd& rhs, int kl, int width,
                const PrioritizedOptions& o, bool projected, bool relaxed, const double* y);
  std::vector<double> top_in_, top_y_;
  int top_rows_ = -1, top_width_ = -1;
  double top_relax_ = 0.0, top_damping_ = 0.0;
  bool top_projected_ = false, top_relaxed_ = false;
};

}  // namespace shaker::ik
