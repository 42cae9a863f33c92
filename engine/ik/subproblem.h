// One quadratic sub-problem of the IK solver (thesis 4.3.6.2) within the current active set of
// joint limits (4.3.6.5), through the "square root of W" substitution: the free variables ξ
// (every live DOF a constraint moves, and a tangent variable per ball joint held on its swing
// cone) with q̇ = q̇0 + T ξ, the objective's unconstrained optimum ξ_c, and with H = T^T M T =
// L L^T the unknown y = L^T (ξ − ξ_c), for which the minimum-norm solution of
// A y = rhs, A = J T L^-T, rhs = −α C − J (q̇0 + T ξ_c), is the constrained optimum.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "ik/joint_limits.h"
#include "ik/prioritized_solve.h"

namespace shaker::ik {

// A free variable of the reduced sub-problem: q̇[c0] += u0 ξ, q̇[c1] += u1 ξ (a single DOF has
// c1 = c0 and u1 = 0).
struct FreeVar {
  int c0 = 0, c1 = -1;
  double u0 = 1.0, u1 = 0.0;
};

// What the sub-problem is built from, per state column (n of them) and constraint row (k).
struct SubproblemInput {
  const double* jac = nullptr;  // J, k × n row-major
  int rows = 0, cols = 0;
  int top_rows = 0;             // rows of the top priority level (the first ones)
  std::span<const double> c;    // C per row
  double alpha = 1.0;           // eq. 4.1
  std::span<const char> colnz;  // bit 2: a top-level row depends on the column, bit 1: a lower one
  std::span<const char> rownz;  // per row: not all zero (empty: every row may be nonzero)
  bool any_reference = false;   // a reference pose pulls every live DOF
  std::span<const char> fixed;  // held on a limit: q̇ = q̇0
  std::span<const int> tangent_of;  // >= 0: moves along tangents[i]
  std::span<const Tangent> tangents;
  std::span<const double> q0dot;          // the known part of the step
  std::span<const double> mass;           // the diagonal mass matrix (used when full is null)
  const Eigen::MatrixXd* full = nullptr;  // the full mass matrix, n × n
  std::span<const double> qref;           // the objective's centre q̇_ref
};

class Subproblem {
 public:
  void reserve(int rows, int cols);
  // The diagonal mass matrix and the objective's centre per column, once per iteration (before
  // its builds; unused with the full matrix).
  void set_mass(std::span<const double> mass, std::span<const double> qref);
  // Builds the sub-problem (in.mass and in.qref as given to set_mass).
  void build(const SubproblemInput& in);

  int variables() const { return int(vars_.size()); }
  // The top level's rows depend only on the first top_variables() variables.
  int top_variables() const { return m_top_; }
  const RowMatrix& a() const { return a_; }
  const Eigen::VectorXd& rhs() const { return rhs_; }
  // y_ref = L^-1 T^T M q̇_ref: the reference pose's pull in y.
  Eigen::VectorXd& yref() { return yref_; }

  // q̇ = q̇0 + T (ξ_c + L^-T y).
  void to_qdot(const Eigen::Ref<const Eigen::VectorXd>& y, std::vector<double>& out) const;

 private:
  std::vector<FreeVar> vars_;
  int m_top_ = 0;
  bool full_ = false;
  std::vector<double> xi_c_, isw_, trial_, col_isw_, col_yref_;
  std::vector<int> vc0_, vc1_, trial_nz_, tangent_vars_;
  std::vector<double> vu0_, vu1_;
  RowMatrix a_;
  Eigen::MatrixXd h_, t_;
  Eigen::VectorXd rhs_, yref_;
};

}  // namespace shaker::ik
